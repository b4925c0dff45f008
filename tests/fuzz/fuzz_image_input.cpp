#include "fuzz_image_input.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace rice_fuzz {

void write_image_input(const std::string& path, const uint8_t* data, size_t size) {
  if (size == 0 || data[0] % 2 == 0) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (size > 1) out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    return;
  }
  const int width = size > 1 ? 1 + data[1] % 64 : 1, height = size > 2 ? 1 + data[2] % 64 : 1;
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(0));
  for (size_t i = 3; i < size && i - 3 < image.total(); ++i) image.data[i - 3] = data[i];
  if (!cv::imwrite(path, image)) {
    std::fprintf(stderr, "rice fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

}  // namespace rice_fuzz
