// The shape model file: a versioned OpenCV FileStorage document (YAML, or
// JSON / gzip by the file's extension: .yml, .yaml, .json, .yml.gz) holding
// the training vectors, labels, feature definition, WPROP weights and the
// tabulated statistics of every feature space, so that riceclassify loads it
// without retraining.
//
//   format: "rice-shape-model"
//   version: 1
//   k, omega, class_names, broken_class
//   features: [{name: ccdc, size: 16}, ...]
//   spaces: [{vectors: n x size float matrix, labels: n x 1 int matrix,
//             wprop_weights: [...], tables: {vote_total: [...], ...}}, ...]
#pragma once

#include <string>

#include "shape_model.h"

namespace rice {

constexpr const char* kShapeModelFormat = "rice-shape-model";
constexpr int kShapeModelVersion = 1;

// Throws std::runtime_error naming the path if it cannot be written.
void save_shape_model(const std::string& path, const ShapeModel& model);

// Throws std::runtime_error naming the path and the problem: missing or
// unreadable, not a rice shape model, a version other than
// kShapeModelVersion, or content that does not fit together.
ShapeModel load_shape_model(const std::string& path);

}  // namespace rice
