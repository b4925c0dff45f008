// What every libFuzzer target of tests/fuzz shares (docs/robustness.md): the
// input written to a file of its own (the readers take paths, as the elements
// do), and the rule a reader must keep: a bad file is an exception whose
// message names the file. Anything else (another exception, a message without
// the path) aborts, so that libFuzzer reports it with the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "stats/batch_stats.h"

namespace rice_fuzz {

// A folder of this process's own (created once, under $TMPDIR or /tmp).
const std::string& work_dir();
// Writes the input to work_dir()/name and returns the path.
std::string write_input(const std::string& name, const uint8_t* data, size_t size);
// Aborts unless what names path (the reader's error must say which file).
void require_names(const std::string& what, const std::string& path);
// Runs one small batch through BatchAccumulator with params (a few kernels of
// fixed lengths and areas, then close_batch): how ricebatch uses a loaded
// mass model, visibility model or band edges.
void run_batch(const rice::BatchParams& params);

}  // namespace rice_fuzz

// Wraps a reader call: an exception naming `path` is the expected outcome for
// a bad file; any other escape aborts.
#define RICE_FUZZ_EXPECT_CLEAR_ERROR(path, ...)                 \
  try {                                                          \
    __VA_ARGS__;                                                 \
  } catch (const std::exception& e) {                            \
    rice_fuzz::require_names(e.what(), path);                    \
  }
