#include "iso_contour.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "kernel_outline.h"

namespace rice::sim {

namespace {

// Sample edges of the padded grid get ids: 2 * (y * cols + x) for the edge
// from sample (x, y) to (x + 1, y), and that + 1 for the edge to (x, y + 1).
struct Grid {
  cv::Mat values;  // CV_64F, padded by one sample of "below" on every side
  double level;
  int64_t horizontal(int x, int y) const { return 2 * (static_cast<int64_t>(y) * values.cols + x); }
  int64_t vertical(int x, int y) const { return horizontal(x, y) + 1; }
  double at(int x, int y) const { return values.at<double>(y, x); }
  // Crossing on an edge, in field pixel coordinates (padding and +0.5 undone).
  cv::Point2d crossing(int64_t id) const {
    const int64_t cell = id / 2;
    const int x = static_cast<int>(cell % values.cols);
    const int y = static_cast<int>(cell / values.cols);
    const int x1 = (id % 2 == 0) ? x + 1 : x;
    const int y1 = (id % 2 == 0) ? y : y + 1;
    const double a = at(x, y);
    const double b = at(x1, y1);
    const double t = (level - a) / (b - a);
    return {x + t * (x1 - x) - 0.5, y + t * (y1 - y) - 0.5};
  }
};

}  // namespace

std::vector<std::vector<cv::Point2d>> iso_contours(const cv::Mat& field, double level) {
  if (field.empty() || field.channels() != 1 || (field.depth() != CV_32F && field.depth() != CV_8U))
    throw std::invalid_argument("iso_contours: the field must be a non-empty one-channel CV_32F or CV_8U image");
  Grid grid;
  grid.level = level;
  // Padding strictly below the level: a value "at" the level counts as above.
  const double below = level - 1.0;
  grid.values = cv::Mat(field.rows + 2, field.cols + 2, CV_64F, cv::Scalar(below));
  field.convertTo(grid.values(cv::Rect(1, 1, field.cols, field.rows)), CV_64F);

  // Each crossing edge is shared by exactly two cells, each of which draws one
  // segment end on it: the segments link into disjoint closed loops.
  std::unordered_map<int64_t, std::pair<int64_t, int64_t>> links;
  auto link = [&](int64_t a, int64_t b) {
    for (auto [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      auto it = links.find(from);
      if (it == links.end()) {
        links.emplace(from, std::pair<int64_t, int64_t>{to, -1});
      } else {
        it->second.second = to;
      }
    }
  };
  for (int y = 0; y + 1 < grid.values.rows; ++y) {
    for (int x = 0; x + 1 < grid.values.cols; ++x) {
      const double v00 = grid.at(x, y), v10 = grid.at(x + 1, y), v01 = grid.at(x, y + 1), v11 = grid.at(x + 1, y + 1);
      const int code = (v00 >= level ? 1 : 0) | (v10 >= level ? 2 : 0) | (v11 >= level ? 4 : 0) | (v01 >= level ? 8 : 0);
      if (code == 0 || code == 15) continue;
      const int64_t top = grid.horizontal(x, y), bottom = grid.horizontal(x, y + 1);
      const int64_t left = grid.vertical(x, y), right = grid.vertical(x + 1, y);
      const bool centre_above = 0.25 * (v00 + v10 + v01 + v11) >= level;
      switch (code) {
        case 1: case 14: link(left, top); break;
        case 2: case 13: link(top, right); break;
        case 3: case 12: link(left, right); break;
        case 4: case 11: link(right, bottom); break;
        case 6: case 9: link(top, bottom); break;
        case 7: case 8: link(left, bottom); break;
        case 5:  // v00 and v11 above
          if (centre_above) { link(left, bottom); link(top, right); } else { link(left, top); link(right, bottom); }
          break;
        case 10:  // v10 and v01 above
          if (centre_above) { link(left, top); link(right, bottom); } else { link(top, right); link(left, bottom); }
          break;
      }
    }
  }

  std::vector<std::vector<cv::Point2d>> contours;
  while (!links.empty()) {
    const int64_t start = links.begin()->first;
    std::vector<cv::Point2d> polygon;
    int64_t previous = -1, current = start;
    for (;;) {
      auto it = links.find(current);
      if (it == links.end()) break;
      polygon.push_back(grid.crossing(current));
      const int64_t next = (it->second.first != previous) ? it->second.first : it->second.second;
      links.erase(it);
      previous = current;
      current = next;
      if (current == start || current < 0) break;
    }
    if (polygon.size() >= 3) contours.push_back(std::move(polygon));
  }
  std::sort(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return polygon_area(a) > polygon_area(b);
  });
  return contours;
}

std::vector<cv::Point2d> largest_iso_contour(const cv::Mat& field, double level) {
  std::vector<std::vector<cv::Point2d>> contours = iso_contours(field, level);
  if (contours.empty()) return {};
  return std::move(contours.front());
}

}  // namespace rice::sim
