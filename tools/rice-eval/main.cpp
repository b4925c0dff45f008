// rice-eval: the evaluation experiments of the thesis, reproduced on this
// project's code. `rice-eval SUBCOMMAND --help` documents each.
#include <cstdio>
#include <cstring>

#include "subcommands.h"

namespace {

const rice_eval::Subcommand kSubcommands[] = {
    {"length", "quantisation (Tables 3.3-3.5) and length definitions (Tables 3.10-3.12)", rice_eval::run_length},
    {"singles", "LWC single-kernel detection against truth (Exp. 4.2-4.4, Tables 4.2-4.4)", rice_eval::run_singles},
    {"tumbling", "foreshortening of tumbling kernels (Exp. 4.5, 4.6, Table 4.5)", rice_eval::run_tumbling},
    {"segment", "contour extraction: Exp. 3.6, 3.7 (Tables 3.6-3.9)", rice_eval::run_segment},
    {"batches", "batch statistics against truth: bias correction, by mass, interval coverage (§4.1, §4.4, §4.5)",
     rice_eval::run_batches},
    {"knn", "K-NN posterior estimators, ten-fold cross-validation (Tables 5.1, 5.2)", rice_eval::run_knn},
    {"cascade", "length rule vs length-then-shape cascade on simulated flows (chapter 5, Fig. 5.1)",
     rice_eval::run_cascade},
    {"calibration", "kernel lengths across a distorted field, per calibration method (§3.1, issue #4)",
     rice_eval::run_calibration},
    {"real", "default chain on the real-kernel scene per variety: singles, length, broken % (docs/real-kernels.md)",
     rice_eval::run_real},
    {"real-shape",
     "shape model on real kernels, leave one variety out; length vs shape vs cascade near tau and on a blend "
     "(docs/real-kernels.md)",
     rice_eval::run_real_shape},
    {"corners", "Feret length of sharp corners and round tips on the sub-pixel boundary, exact shapes (docs/length.md)",
     rice_eval::run_corners},
    {"photo-edges", "the default length on the kernel photos themselves, area-averaged to frame scales, no scene "
     "(docs/real-kernels.md)",
     rice_eval::run_photo_edges},
    {nullptr, nullptr, nullptr},  // (end of table)
};

void print_help() {
  std::printf(
      "Usage: rice-eval SUBCOMMAND [OPTION...]\n"
      "Runs an evaluation experiment of the thesis on this project's code and prints\n"
      "its table. `rice-eval SUBCOMMAND --help` documents a subcommand.\n\nSubcommands:\n");
  for (const auto& s : kSubcommands)
    if (s.name) std::printf("  %-12s %s\n", s.name, s.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& s : kSubcommands)
    if (s.name && !std::strcmp(argv[1], s.name)) return s.run(argc - 1, argv + 1);
  std::fprintf(stderr, "rice-eval: unknown subcommand '%s' (see rice-eval --help)\n", argv[1]);
  return 2;
}
