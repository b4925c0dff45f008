#include "shape_model.h"

#include <stdexcept>

#include "../knn/posterior_combination.h"

namespace rice {

void validate(const ShapeModel& m) {
  if (m.features.empty()) throw std::invalid_argument("shape model: no feature");
  if (m.spaces.size() != m.features.size())
    throw std::invalid_argument("shape model: " + std::to_string(m.spaces.size()) + " trained spaces for " +
                                std::to_string(m.features.size()) + " features");
  for (size_t i = 0; i < m.spaces.size(); ++i) {
    const KnnFeatureModel& s = m.spaces[i];
    if (m.features[i].size < 2) throw std::invalid_argument("shape model: feature size below 2");
    if (s.dim() != m.features[i].size)
      throw std::invalid_argument(std::string("shape model: feature ") + to_string(m.features[i].feature) +
                                  " has size " + std::to_string(m.features[i].size) + " but its vectors have " +
                                  std::to_string(s.dim()) + " elements");
    if (s.k() != m.spaces.front().k() || s.omega() != m.spaces.front().omega() ||
        s.num_classes() != m.spaces.front().num_classes() || s.training().size() != m.spaces.front().training().size())
      throw std::invalid_argument("shape model: the feature spaces differ in K, Omega, classes or training rows");
  }
  if (static_cast<int>(m.class_names.size()) < m.spaces.front().num_classes())
    throw std::invalid_argument("shape model: " + std::to_string(m.class_names.size()) + " class names for " +
                                std::to_string(m.spaces.front().num_classes()) + " classes");
  if (m.broken_class < 0 || m.broken_class >= static_cast<int>(m.class_names.size()))
    throw std::invalid_argument("shape model: the broken class index is not a class");
}

ShapeModel train_shape_model(const std::vector<std::string>& class_names, const std::string& broken_label,
                             const std::vector<ShapeFeatureSpec>& features, const std::vector<LabelledVectors>& spaces,
                             const KnnModelParams& params) {
  if (features.size() != spaces.size() || features.empty())
    throw std::invalid_argument("shape model: one set of vectors per feature is needed");
  ShapeModel m;
  m.class_names = class_names;
  m.broken_class = -1;
  for (size_t j = 0; j < class_names.size(); ++j)
    if (class_names[j] == broken_label) m.broken_class = static_cast<int>(j);
  if (m.broken_class < 0) {
    std::string names;
    for (const auto& n : class_names) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("shape model: no class is named '" + broken_label + "' (classes: " + names + ")");
  }
  m.features = features;
  for (size_t i = 0; i < spaces.size(); ++i) {
    if (spaces[i].labels != spaces.front().labels)
      throw std::invalid_argument("shape model: the feature spaces do not hold the same rows with the same labels");
    LabelledVectors s = spaces[i];
    s.num_classes = static_cast<int>(class_names.size());
    m.spaces.emplace_back(s, params);
  }
  validate(m);
  return m;
}

std::vector<LabelledVectors> shape_feature_spaces(const std::vector<std::vector<cv::Point2d>>& contours_mm,
                                                  const std::vector<int>& labels,
                                                  const std::vector<ShapeFeatureSpec>& features, int num_classes) {
  if (contours_mm.size() != labels.size())
    throw std::invalid_argument("shape feature spaces: " + std::to_string(contours_mm.size()) + " contours but " +
                                std::to_string(labels.size()) + " labels");
  if (features.empty() || num_classes < 1) throw std::invalid_argument("shape feature spaces: no feature, or no class");
  std::vector<LabelledVectors> spaces(features.size());
  for (size_t r = 0; r < contours_mm.size(); ++r) {
    if (labels[r] < 0 || labels[r] >= num_classes)
      throw std::invalid_argument("shape feature spaces: row " + std::to_string(r) + " has label " +
                                  std::to_string(labels[r]) + ", not a class below " + std::to_string(num_classes));
    try {
      for (size_t f = 0; f < features.size(); ++f)
        spaces[f].add(compute_shape_feature(contours_mm[r], features[f]), labels[r]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("shape feature spaces: row " + std::to_string(r) + ": " + e.what());
    }
  }
  for (auto& s : spaces) s.num_classes = num_classes;
  return spaces;
}

Posterior shape_posterior(const ShapeModel& model, const std::vector<cv::Point2d>& contour_mm, KnnEstimator estimator,
                          int k) {
  std::vector<Posterior> parts;
  parts.reserve(model.spaces.size());
  for (size_t i = 0; i < model.spaces.size(); ++i)
    parts.push_back(model.spaces[i].posterior(compute_shape_feature(contour_mm, model.features[i]), estimator, k));
  return combine_posteriors(parts);
}

}  // namespace rice
