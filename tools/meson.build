# CLIs
