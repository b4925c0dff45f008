// rice-eval: the evaluation experiments of the thesis, reproduced on this
// project's code. `rice-eval SUBCOMMAND --help` documents each.
#include <cstdio>
#include <cstring>

#include "subcommands.h"

namespace {

const rice_eval::Subcommand kSubcommands[] = {
    {nullptr, nullptr, nullptr},  // (end of table)
};

void print_help() {
  std::printf(
      "Usage: rice-eval SUBCOMMAND [OPTION...]\n"
      "Runs an evaluation experiment of the thesis on this project's code and prints\n"
      "its table. `rice-eval SUBCOMMAND --help` documents a subcommand.\n\nSubcommands:\n");
  for (const auto& s : kSubcommands)
    if (s.name) std::printf("  %-10s %s\n", s.name, s.summary);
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
