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
int run_length(int argc, char** argv);  // eval_length.cpp: thesis §3.2, §3.4
int run_singles(int argc, char** argv);   // eval_singles.cpp: thesis §4.2
int run_tumbling(int argc, char** argv);  // eval_tumbling.cpp: thesis §4.3
int run_segment(int argc, char** argv);  // eval_segment.cpp: thesis §3.3.3
int run_batches(int argc, char** argv);  // eval_batches.cpp: thesis §4.1, §4.4, §4.5
int run_knn(int argc, char** argv);  // eval_knn.cpp: thesis §5.1 (Tables 5.1, 5.2)
int run_cascade(int argc, char** argv);  // eval_cascade.cpp: thesis chapter 5 cascade (Fig. 5.1)
int run_calibration(int argc, char** argv);  // eval_calibration.cpp: thesis §3.1, lengths across a distorted field
int run_real(int argc, char** argv);  // eval_real.cpp: the default chain on the real-kernel scene, per variety
int run_real_shape(int argc, char** argv);  // eval_real_shape.cpp: the shape model on real kernels, per variety
int run_corners(int argc, char** argv);  // eval_corners.cpp: the sub-pixel boundary at sharp corners
int run_photo_edges(int argc, char** argv);  // eval_photo_edges.cpp: the default length on the kernel photos themselves
}  // namespace rice_eval
