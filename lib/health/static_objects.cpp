#include "static_objects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace rice {

StaticObjectDetector::StaticObjectDetector(const StaticObjectParams& params) : params_(params) {
  if (params_.cell_px < 1) throw std::invalid_argument("StaticObjectParams.cell_px must be >= 1");
  if (!(params_.window_frames >= 1.0)) throw std::invalid_argument("StaticObjectParams.window_frames must be >= 1");
  if (!(params_.min_presence > 0.0 && params_.min_presence <= 1.0))
    throw std::invalid_argument("StaticObjectParams.min_presence must be in (0, 1]");
}

void StaticObjectDetector::update(cv::Size frame_size, const std::vector<cv::Point2d>& centroids) {
  const int cell = params_.cell_px;
  if (frame_size != frame_size_) {
    frame_size_ = frame_size;
    const cv::Size cells((frame_size.width + cell - 1) / cell, (frame_size.height + cell - 1) / cell);
    presence_ = cv::Mat::zeros(cells, CV_32F);
    position_x_ = cv::Mat::zeros(cells, CV_32F);
    position_y_ = cv::Mat::zeros(cells, CV_32F);
  }
  const float keep = static_cast<float>(1.0 - 1.0 / params_.window_frames);
  presence_ *= keep;
  const float gain = 1.0f - keep;
  std::vector<int> hit;  // cells already counted this frame: two centroids in one cell count once
  for (const cv::Point2d& c : centroids) {
    if (!(c.x >= 0.0 && c.y >= 0.0 && c.x < frame_size.width && c.y < frame_size.height)) continue;
    const int cx = static_cast<int>(c.x) / cell, cy = static_cast<int>(c.y) / cell;
    const int index = cy * presence_.cols + cx;
    if (std::find(hit.begin(), hit.end(), index) != hit.end()) continue;
    hit.push_back(index);
    float& p = presence_.at<float>(cy, cx);
    // Weighted into the cell's mean position by its share of the presence.
    const float share = gain / (p + gain);
    position_x_.at<float>(cy, cx) += share * (static_cast<float>(c.x) - position_x_.at<float>(cy, cx));
    position_y_.at<float>(cy, cx) += share * (static_cast<float>(c.y) - position_y_.at<float>(cy, cx));
    p += gain;
  }
}

std::vector<cv::Point2d> StaticObjectDetector::static_positions() const {
  std::vector<cv::Point2d> found;
  if (presence_.empty()) return found;
  cv::Mat summed;
  cv::boxFilter(presence_, summed, CV_32F, cv::Size(3, 3), cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
  struct Peak {
    float score;
    int x, y;
  };
  std::vector<Peak> peaks;
  const float threshold = static_cast<float>(params_.min_presence);
  for (int y = 0; y < summed.rows; ++y)
    for (int x = 0; x < summed.cols; ++x)
      if (summed.at<float>(y, x) >= threshold) peaks.push_back({summed.at<float>(y, x), x, y});
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.score != b.score ? a.score > b.score : (a.y != b.y ? a.y < b.y : a.x < b.x);
  });
  std::vector<Peak> kept;
  for (const Peak& p : peaks) {
    // One object per neighbourhood: a peak within two cells of a stronger one is the same object.
    const bool near = std::any_of(kept.begin(), kept.end(),
                                  [&](const Peak& q) { return std::abs(q.x - p.x) <= 2 && std::abs(q.y - p.y) <= 2; });
    if (near) continue;
    kept.push_back(p);
    double weight = 0.0, sx = 0.0, sy = 0.0;
    for (int y = std::max(0, p.y - 1); y <= std::min(presence_.rows - 1, p.y + 1); ++y)
      for (int x = std::max(0, p.x - 1); x <= std::min(presence_.cols - 1, p.x + 1); ++x) {
        const double w = presence_.at<float>(y, x);
        weight += w;
        sx += w * position_x_.at<float>(y, x);
        sy += w * position_y_.at<float>(y, x);
      }
    found.emplace_back(sx / weight, sy / weight);
  }
  return found;
}

}  // namespace rice
