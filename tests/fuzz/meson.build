# libFuzzer targets for every file the chain reads (make fuzz,
# docs/robustness.md). Built only in a clang build of their own with
# -Dfuzz=true (scripts/fuzz.sh sets it up with AddressSanitizer and UBSan);
# the seed corpora are in corpus/<target>/.
fuzz_targets = [
  'fuzz_calibration_file',
  'fuzz_shape_model_file',
  'fuzz_visibility_model',
  'fuzz_mass_model',
  'fuzz_band_edges',
  'fuzz_blend',
  'fuzz_thumbnail_folder',
  'fuzz_kernel_photos',
]
fuzz_support = static_library('fuzz_support', 'fuzz_support.cpp', 'fuzz_image_input.cpp',
  dependencies : rice_dep)
foreach t : fuzz_targets
  executable(t, t + '.cpp', link_with : fuzz_support, dependencies : rice_dep,
    cpp_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
endforeach
