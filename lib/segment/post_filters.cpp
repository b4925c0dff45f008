#include "post_filters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include <opencv2/imgproc.hpp>

namespace rice {

namespace {

void validate(const PostFilterParams& params) {
  if (!std::isfinite(params.dust_area_px) || params.dust_area_px < 0.0) {
    throw std::invalid_argument("PostFilterParams.dust_area_px must be >= 0, got " +
                                std::to_string(params.dust_area_px));
  }
  if (!std::isfinite(params.clump_area_px) || params.clump_area_px < params.dust_area_px) {
    throw std::invalid_argument("PostFilterParams.clump_area_px must be finite and >= dust_area_px, got " +
                                std::to_string(params.clump_area_px));
  }
}

}  // namespace

std::vector<SegmentedObject> extract_objects(const cv::Mat& binary, const PostFilterParams& params) {
  validate(params);
  if (binary.empty()) throw std::invalid_argument("extract_objects: binary is empty");
  if (binary.type() != CV_8UC1) {
    throw std::invalid_argument("extract_objects: binary must be CV_8UC1 (8-bit, one channel)");
  }

  // §3.3.2 filters 1-2: tracing only the outer boundaries of 8-connected
  // objects fills the holes by construction. OpenCV 4 pads the image with a
  // zero border internally, so objects on the frame border are traced along
  // it (not clipped) and keep their border pixels.
  std::vector<Contour> contours;
  cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);

  std::vector<SegmentedObject> objects;
  objects.reserve(contours.size());
  cv::Mat filled;
  std::vector<Contour> one_contour(1);  // drawContours takes a list; avoids copying each contour
  for (Contour& contour : contours) {
    SegmentedObject object;
    object.bbox = cv::boundingRect(contour);
    // Exact pixel count and centre of mass of the filled object: filling the
    // traced boundary reproduces the object's pixels plus its holes (a
    // polygon formula such as contourArea + perimeter / 2 + 1 is not exact on
    // one-pixel-thin parts).
    filled.create(object.bbox.size(), CV_8UC1);
    filled.setTo(0);
    one_contour[0] = std::move(contour);
    cv::drawContours(filled, one_contour, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                     -object.bbox.tl());
    const cv::Moments moments = cv::moments(filled, true);
    object.area_px = moments.m00;
    object.centroid_px = cv::Point2d(object.bbox.x + moments.m10 / moments.m00,
                                     object.bbox.y + moments.m01 / moments.m00);
    object.touches_edge = object.bbox.x == 0 || object.bbox.y == 0 ||
                          object.bbox.x + object.bbox.width == binary.cols ||
                          object.bbox.y + object.bbox.height == binary.rows;
    // §3.3.2 filters 3-5; an edge object is incomplete whatever its area, so edge wins.
    if (object.touches_edge) {
      object.flag = SegmentFlag::edge;
    } else if (object.area_px > params.clump_area_px) {
      object.flag = SegmentFlag::clump;
    } else if (object.area_px < params.dust_area_px) {
      object.flag = SegmentFlag::dust;
    }
    object.contour = std::move(one_contour[0]);
    objects.push_back(std::move(object));
  }

  // Top to bottom, then left to right; distinct objects cannot share a
  // starting contour point, which settles any remaining tie.
  std::sort(objects.begin(), objects.end(), [](const SegmentedObject& a, const SegmentedObject& b) {
    return std::make_tuple(a.bbox.y, a.bbox.x, a.contour.front().y, a.contour.front().x) <
           std::make_tuple(b.bbox.y, b.bbox.x, b.contour.front().y, b.contour.front().x);
  });
  return objects;
}

}  // namespace rice
