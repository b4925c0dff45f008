# The two commands of the README: `make demo` and `make test`.
# Both install any missing Debian packages first (scripts/install-deps.sh).
# `make test` also runs each fuzz target on FUZZ_CI_RUNS inputs from a fixed seed
# (the same inputs on every machine).
BUILD ?= build
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_CI_RUNS ?= 4000
FRAMES ?= 1000000

.PHONY: all deps configure build test demo bench soak fuzz sanitize clean

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD)/build.ninja ]; then meson setup $(BUILD); fi

build: configure
	ninja -C $(BUILD)

test: build
	meson test -C $(BUILD) --print-errorlogs --num-processes 2
	FUZZ_RUNS=$(FUZZ_CI_RUNS) ./scripts/fuzz.sh $(FUZZ_BUILD)

demo: build
	./scripts/demo.sh $(BUILD)

bench: build
	./scripts/bench.sh $(BUILD)

# The endurance run: make soak FRAMES=20000 (docs/endurance.md).
soak: build
	./scripts/soak.sh $(BUILD) $(FRAMES)

# The libFuzzer targets, FUZZ_SECONDS each, in a clang build of their own (docs/robustness.md).
fuzz: deps
	./scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The library's, MQTT spool's and elements' tests under AddressSanitizer, LeakSanitizer and
# UBSan (clang, the fuzz build; tests/sanitizer sets the options and suppressions).
sanitize: deps
	./scripts/sanitizer-build.sh $(FUZZ_BUILD)
	meson test -C $(FUZZ_BUILD) --print-errorlogs --num-processes 2

clean:
	rm -rf $(BUILD) $(FUZZ_BUILD)
