// Reading OpenCV FileStorage nodes of files the chain did not write itself
// (calibration, shape, visibility and mass model files): a matrix whose
// header declares more values than it holds is refused before OpenCV
// allocates for the header (a file saying rows: 2147483647 asked for 32 GB;
// found by fuzz_shape_model_file, docs/robustness.md).
#pragma once

#include <string>

#include <opencv2/core/persistence.hpp>

namespace rice {

// The !!opencv-matrix at node (an empty cv::Mat when the node is absent).
// Throws std::runtime_error naming `name` when the node is not a matrix or
// its rows x cols x channels differ from the number of values it holds.
cv::Mat read_checked_matrix(const cv::FileNode& node, const std::string& name);

// Checks the text of a file before cv::FileStorage parses it. OpenCV 4.6's
// YAML parser never returns on a document marker with content after it
// ("---   a: 1.8" followed by an indented line; found by fuzz_mass_model),
// which files the chain writes never hold. Returns "" when the file may be
// parsed, else what is wrong, with its line number; a file that cannot be
// read returns "" (the caller's open reports that).
std::string yaml_text_problem(const std::string& path);

}  // namespace rice
