// A frame's identity by content: the 64-bit FNV-1a hash of its bytes, row by
// row. rice-fake-camera writes it for each frame of its cycle, and the camera
// test hashes each buffer aravissrc delivers: the sequence of cycle positions
// received is the camera's own frame counter, so a dropped frame shows as a
// skipped position whatever the machine's load does to the timestamps.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rice_tools {

inline uint64_t fnv1a_update(uint64_t hash, const uint8_t* bytes, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

// rows x row_bytes bytes, rows stride bytes apart.
inline uint64_t frame_content_hash(const uint8_t* data, size_t rows, size_t row_bytes, size_t stride) {
  uint64_t hash = 0xcbf29ce484222325ULL;
  for (size_t r = 0; r < rows; ++r) hash = fnv1a_update(hash, data + r * stride, row_bytes);
  return hash;
}

}  // namespace rice_tools
