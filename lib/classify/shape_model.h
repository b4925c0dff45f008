// A trained shape classifier (chapter 5, §5.2): one K-NN posterior estimator
// per shape feature (CCDC, VEL, CH), their posteriors combined by eq. 2.37.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../knn/estimator_kind.h"
#include "../knn/knn_feature_model.h"
#include "../shape/shape_features.h"

namespace rice {

struct ShapeModel {
  std::vector<std::string> class_names;    // label of class index j
  int broken_class = 0;                    // index of the class whose posterior is p_broken
  std::vector<ShapeFeatureSpec> features;  // one feature space each
  std::vector<KnnFeatureModel> spaces;     // trained on that feature, same order

  int k() const { return spaces.empty() ? 0 : spaces.front().k(); }
};

// Checks that the model is usable: at least one feature, one space per
// feature with the feature's size as its dimension, the same K, Omega and
// class count everywhere, class names for every class and broken_class among
// them. Throws std::invalid_argument naming what is wrong.
void validate(const ShapeModel& model);

// Trains one KnnFeatureModel per feature space. spaces[i] holds the vectors of
// features[i] (same rows, same labels, labels index class_names). broken_label
// names the broken class. Throws std::invalid_argument when the spaces or
// labels disagree, broken_label is not a class, or training fails.
ShapeModel train_shape_model(const std::vector<std::string>& class_names, const std::string& broken_label,
                             const std::vector<ShapeFeatureSpec>& features, const std::vector<LabelledVectors>& spaces,
                             const KnnModelParams& params);

// The vectors train_shape_model takes from labelled kernel contours (mm): one
// LabelledVectors per feature, row i from contours_mm[i] with label labels[i]
// (a class index below num_classes). Throws std::invalid_argument when the
// sizes disagree, a label is out of range, or a contour the features cannot
// use (naming its row).
std::vector<LabelledVectors> shape_feature_spaces(const std::vector<std::vector<cv::Point2d>>& contours_mm,
                                                  const std::vector<int>& labels,
                                                  const std::vector<ShapeFeatureSpec>& features, int num_classes);

// The class posterior of a kernel whose contour (in mm) is given: each
// feature's posterior by `estimator`, combined by eq. 2.37. k = 0 uses the
// model's K. Throws std::invalid_argument for a contour the features cannot
// use, or an estimator / K the model cannot answer.
Posterior shape_posterior(const ShapeModel& model, const std::vector<cv::Point2d>& contour_mm, KnnEstimator estimator,
                          int k = 0);

}  // namespace rice
