// Kernel thumbnails for labelling (thesis Exp. 4.8 and 5.4): one small binary
// PNG per object, in one sub-folder per status, so that a person can correct
// the labels by moving files between folders.
//
// Layout: DIR/<label>/f<frame, 6 digits>_o<id, 4 digits>.png, e.g.
// DIR/single/f000012_o0003.png. <label> is a status name (single, touching,
// edge, clump, dust) or any other folder name a person creates (e.g. broken,
// head): the reader takes every sub-folder as a label. The image is the
// object's filled region, 255 on 0, over its bounding box padded by
// kThumbnailPadding pixels on each side, so that its contour can be traced
// again exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

constexpr int kThumbnailPadding = 2;

struct LabelledThumbnail {
  std::string label;   // the sub-folder the file is in
  uint64_t frame = 0;  // from the file name
  uint32_t id = 0;     // from the file name
  std::string path;
  cv::Mat mask;        // CV_8UC1, 255 = object
};

// The mask image of one object (contour in image pixels): its filled region
// over the padded bounding box.
cv::Mat thumbnail_mask(ContourView contour);

// Writes DIR/<label>/f..._o....png, creating the sub-folder when needed.
// Throws std::runtime_error naming the path when it cannot be written.
std::string write_thumbnail(const std::string& dir, const std::string& label, uint64_t frame, uint32_t id,
                            const cv::Mat& mask);

// Reads every sub-folder of dir as a label and every f*_o*.png in it as a
// thumbnail, sorted by label, frame and id. Files whose names do not follow
// the pattern are skipped and listed in skipped (if given). Throws
// std::runtime_error if dir is not a readable folder or an image cannot be read.
std::vector<LabelledThumbnail> read_thumbnail_folder(const std::string& dir,
                                                     std::vector<std::string>* skipped = nullptr);

// The outer contour of a thumbnail's object (the largest one if several).
Contour thumbnail_contour(const cv::Mat& mask);

}  // namespace rice
