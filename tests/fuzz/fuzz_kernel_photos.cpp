// libFuzzer target: a kernel photo folder (ricesimsrc kernels=, rice-sim
// --kernels; lib/sim/kernel_photos.h) holding one photo: loaded (the kernel
// found in it, or the photo skipped with a reason), or an error naming the
// photo.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "fuzz_image_input.h"
#include "fuzz_support.h"
#include "sim/kernel_photos.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string dir = rice_fuzz::work_dir() + "/kernels";
  std::filesystem::create_directories(dir + "/Basmati");
  const std::string path = dir + "/Basmati/basmati (1).png";
  rice_fuzz::write_image_input(path, data, size);
  try {
    const rice::sim::KernelPhotoSet set = rice::sim::load_kernel_photos(dir);
    for (const rice::sim::SkippedPhoto& s : set.skipped)
      if (s.reason.empty()) {
        std::fprintf(stderr, "rice fuzz: %s skipped without a reason\n", s.file.c_str());
        std::abort();
      }
  } catch (const std::exception& e) {
    // The photo that cannot be decoded, or the folder that holds none (a photo no decoder knows).
    const std::string what = e.what();
    if (what.find(path) == std::string::npos && what.find(dir) == std::string::npos) rice_fuzz::require_names(what, path);
  }
  return 0;
}
