#include "enclosing_box.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rice {

std::vector<cv::Point2d> pixel_square_hull(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("pixel_square_hull: contour is empty");
  std::vector<cv::Point> centres(contour.begin(), contour.end());
  std::vector<cv::Point> centre_hull;
  cv::convexHull(centres, centre_hull);
  if (centre_hull.empty()) centre_hull.push_back(contour[0]);
  // The hull of the squares is the hull of the centre hull's vertices' corners.
  std::vector<cv::Point2f> corners;
  corners.reserve(4 * centre_hull.size());
  for (const cv::Point& c : centre_hull) {
    for (const float dx : {-0.5f, 0.5f})
      for (const float dy : {-0.5f, 0.5f}) corners.emplace_back(c.x + dx, c.y + dy);
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  return std::vector<cv::Point2d>(hull.begin(), hull.end());
}

LengthMeasure rotating_calipers(ContourView contour) {
  const std::vector<cv::Point2d> hull = pixel_square_hull(contour);
  LengthMeasure m;
  for (size_t i = 0; i < hull.size(); ++i) {
    for (size_t j = i + 1; j < hull.size(); ++j) {
      const double d = cv::norm(hull[j] - hull[i]);
      if (d > m.length) {
        m.length = d;
        m.end0 = hull[i];
        m.end1 = hull[j];
      }
    }
  }
  return m;
}

LengthMeasure bounding_box(ContourView contour) {
  if (contour.empty()) throw std::invalid_argument("bounding_box: contour is empty");
  std::vector<cv::Point> points(contour.begin(), contour.end());
  const cv::Rect box = cv::boundingRect(points);  // width = x_max - x_min + 1: the pixel squares
  const cv::Point2d centre(box.x - 0.5 + 0.5 * box.width, box.y - 0.5 + 0.5 * box.height);
  LengthMeasure m;
  if (box.width >= box.height) {
    m.length = box.width;
    m.end0 = centre - cv::Point2d(0.5 * box.width, 0.0);
    m.end1 = centre + cv::Point2d(0.5 * box.width, 0.0);
  } else {
    m.length = box.height;
    m.end0 = centre - cv::Point2d(0.0, 0.5 * box.height);
    m.end1 = centre + cv::Point2d(0.0, 0.5 * box.height);
  }
  return m;
}

LengthMeasure minimum_bounding_box(ContourView contour) {
  const std::vector<cv::Point2d> hull = pixel_square_hull(contour);
  const std::vector<cv::Point2f> points(hull.begin(), hull.end());
  const cv::RotatedRect box = cv::minAreaRect(points);
  const double angle = box.angle * CV_PI / 180.0;
  // RotatedRect: size.width runs along (cos angle, sin angle).
  cv::Point2d along(std::cos(angle), std::sin(angle));
  double length = box.size.width;
  if (box.size.height > box.size.width) {
    along = cv::Point2d(-along.y, along.x);
    length = box.size.height;
  }
  LengthMeasure m;
  m.length = length;
  const cv::Point2d centre(box.center.x, box.center.y);
  m.end0 = centre - 0.5 * length * along;
  m.end1 = centre + 0.5 * length * along;
  return m;
}

}  // namespace rice
