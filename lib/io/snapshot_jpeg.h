// A frame as JPEG bytes, for the retained snapshot ricepublish sends to a
// screen (docs/mill.md, "Topics"): grey or colour, 8 or 16 bits.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace rice {

enum class ChannelOrder { bgr, rgb };

constexpr int kSnapshotJpegQuality = 85;  // a readable annotated view at a tenth of the raw size

// image: CV_8UC1, CV_16UC1 (scaled so that its brightest pixel is 255: a
// Mono12 frame fills 0..4095 of 16 bits), CV_8UC3 or CV_8UC4 (the fourth
// channel is ignored), in the given channel order. Throws
// std::invalid_argument for another type or an empty image.
std::vector<uint8_t> encode_snapshot_jpeg(const cv::Mat& image, ChannelOrder order = ChannelOrder::bgr,
                                          int quality = kSnapshotJpegQuality);

}  // namespace rice
