// The input of the image-folder targets: the first byte picks how the rest
// becomes a file. Even: the rest is the file as it is (what a damaged or
// mislabelled file gives the decoder). Odd: the rest is a small grey image
// (width, height, pixels) written as a sound PNG, so that the fuzzer explores
// what the reader does with the pixels of a file that decodes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace rice_fuzz {

// Writes the input as path (a .png name) the way the first byte says.
void write_image_input(const std::string& path, const uint8_t* data, size_t size);

}  // namespace rice_fuzz
