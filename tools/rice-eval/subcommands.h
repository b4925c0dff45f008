// The subcommands of rice-eval, one file each. Each takes the arguments after
// its name (argv[0] is the subcommand's name) and returns the exit code.
#pragma once

namespace rice_eval {

struct Subcommand {
  const char* name;
  const char* summary;  // one line for `rice-eval --help`
  int (*run)(int argc, char** argv);
};

// The registered subcommands, in the order `rice-eval --help` lists them.
// Add a subcommand: declare its run function here and add a row in main.cpp.
}  // namespace rice_eval
