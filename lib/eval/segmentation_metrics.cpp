#include "segmentation_metrics.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace rice {

namespace {

void validate_pair(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi, const char* function) {
  if (binary.empty() || truth.empty() || binary.type() != CV_8UC1 || truth.type() != CV_8UC1) {
    throw std::invalid_argument(std::string(function) + ": binary and truth must be non-empty CV_8UC1 images");
  }
  if (binary.size() != truth.size()) {
    throw std::invalid_argument(std::string(function) + ": binary and truth differ in size");
  }
  if (roi.empty() || (roi & cv::Rect(0, 0, binary.cols, binary.rows)) != roi) {
    throw std::invalid_argument(std::string(function) + ": the ROI must be non-empty and inside the images");
  }
}

// Mean over the pixels of `from` of the distance to the nearest pixel of `to`
// (both non-empty edge maps of the ROI).
double mean_nearest_distance(const cv::Mat& from, const cv::Mat& to) {
  cv::Mat not_to;
  cv::compare(to, 0, not_to, cv::CMP_EQ);  // distanceTransform measures to the nearest zero
  cv::Mat distance;
  cv::distanceTransform(not_to, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return cv::mean(distance, from)[0];
}

// The foreground edges of mask inside roi (CV_8UC1, roi's size), made on the
// ROI grown by one pixel: the same pixels as foreground_edges(mask)(roi),
// without eroding the whole image.
cv::Mat edges_in_roi(const cv::Mat& mask, const cv::Rect& roi) {
  const cv::Rect grown =
      cv::Rect(roi.x - 1, roi.y - 1, roi.width + 2, roi.height + 2) & cv::Rect(0, 0, mask.cols, mask.rows);
  return foreground_edges(mask(grown))(cv::Rect(roi.x - grown.x, roi.y - grown.y, roi.width, roi.height));
}

}  // namespace

cv::Mat foreground_edges(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) {
    throw std::invalid_argument("foreground_edges: mask must be a non-empty CV_8UC1 image");
  }
  cv::Mat foreground;
  cv::compare(mask, 0, foreground, cv::CMP_NE);
  cv::Mat interior;
  // Outside the image is background: a constant 0 border erodes the border pixels.
  cv::erode(foreground, interior, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)), cv::Point(-1, -1), 1,
            cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat edges;
  cv::subtract(foreground, interior, edges);
  return edges;
}

double misclassification_error(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi) {
  validate_pair(binary, truth, roi, "misclassification_error");
  cv::Mat b;
  cv::Mat g;
  cv::compare(binary(roi), 0, b, cv::CMP_NE);
  cv::compare(truth(roi), 0, g, cv::CMP_NE);
  cv::Mat differ;
  cv::bitwise_xor(b, g, differ);
  return static_cast<double>(cv::countNonZero(differ)) / roi.area();
}

double edge_mismatch_error(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi) {
  validate_pair(binary, truth, roi, "edge_mismatch_error");
  const cv::Mat binary_edges = edges_in_roi(binary, roi);
  const cv::Mat truth_edges = edges_in_roi(truth, roi);
  const int truth_count = cv::countNonZero(truth_edges);
  if (truth_count == 0) return cv::countNonZero(binary_edges) == 0 ? 0.0 : 1.0;
  cv::Mat both;
  cv::bitwise_and(binary_edges, truth_edges, both);
  return 1.0 - static_cast<double>(cv::countNonZero(both)) / truth_count;
}

double modified_hausdorff_distance(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi) {
  validate_pair(binary, truth, roi, "modified_hausdorff_distance");
  const cv::Mat binary_edges = edges_in_roi(binary, roi);
  const cv::Mat truth_edges = edges_in_roi(truth, roi);
  const bool binary_empty = cv::countNonZero(binary_edges) == 0;
  const bool truth_empty = cv::countNonZero(truth_edges) == 0;
  if (binary_empty && truth_empty) return 0.0;
  const double cap = std::hypot(roi.width - 1.0, roi.height - 1.0);
  if (binary_empty || truth_empty) return cap;
  const double forward = mean_nearest_distance(binary_edges, truth_edges);
  const double backward = mean_nearest_distance(truth_edges, binary_edges);
  return std::min(cap, std::max(forward, backward));
}

std::vector<double> normalise_by_maximum(const std::vector<double>& values) {
  double maximum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument("normalise_by_maximum: values must be finite and >= 0, got " + std::to_string(v));
    }
    maximum = std::max(maximum, v);
  }
  std::vector<double> normalised(values.size(), 0.0);
  if (maximum > 0.0) {
    for (size_t i = 0; i < values.size(); ++i) normalised[i] = values[i] / maximum;
  }
  return normalised;
}

SegmentationScores score_segmentation(const cv::Mat& binary, const cv::Mat& truth, const cv::Rect& roi) {
  SegmentationScores scores;
  scores.misclassification = misclassification_error(binary, truth, roi);
  scores.edge_mismatch = edge_mismatch_error(binary, truth, roi);
  scores.hausdorff_px = modified_hausdorff_distance(binary, truth, roi);
  return scores;
}

}  // namespace rice
