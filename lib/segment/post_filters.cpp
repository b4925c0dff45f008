#include "post_filters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>

#include <opencv2/imgproc.hpp>
#include <opencv2/imgproc/imgproc_c.h>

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

struct RegionSums {
  int64_t count = 0;
  int64_t sum_x = 0;
  int64_t sum_y = 0;
};

// Pixel count and coordinate sums of the non-zero pixels of a mask (any
// stride; exact integers; cv::moments is several times slower on small masks).
RegionSums region_sums(const cv::Mat& mask) {
  RegionSums sums;
  const int width = mask.cols;
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* row = mask.ptr<uint8_t>(y);
    int32_t row_count = 0;
    int32_t row_sum_x = 0;  // < width^2 / 2: fits for any frame up to 65,535 wide
    for (int x = 0; x < width; ++x) {
      row_count += row[x] != 0 ? 1 : 0;
      row_sum_x += row[x] != 0 ? x : 0;
    }
    sums.count += row_count;
    sums.sum_x += row_sum_x;
    sums.sum_y += static_cast<int64_t>(row_count) * y;
  }
  return sums;
}

}  // namespace

PostFilterParams post_filter_params_in_px(const PostFilterAreasMm2& areas, double pixel_area_mm2) {
  if (!std::isfinite(pixel_area_mm2) || pixel_area_mm2 <= 0.0)
    throw std::invalid_argument("post_filter_params_in_px: pixel_area_mm2 must be > 0, got " +
                                std::to_string(pixel_area_mm2));
  PostFilterParams params;
  params.dust_area_px = areas.dust_area_mm2 / pixel_area_mm2;
  params.clump_area_px = areas.clump_area_mm2 / pixel_area_mm2;
  validate(params);
  return params;
}

namespace {

// §3.3.2 filters 1-2: an object is an 8-connected component with its holes
// filled, i.e. the region inside an outermost boundary. The outermost
// boundaries of the frame inside a zero border (so that objects on the frame's
// edge are traced along it, not clipped, and keep their edge pixels), in frame
// coordinates, and whether each has a hole. OpenCV's tracer (Suzuki and Abe's
// border following, the one cv::findContours runs on its bordered copy of the
// frame) through its C interface, which traces the buffer where it lies; the
// full tree is traced (at about the cost of the outer boundaries alone) to
// know which objects have holes.
void trace_outermost(cv::Mat& bordered, std::vector<Contour>& contours, std::vector<uint8_t>& has_hole) {
  struct Storage {  // the tracer's memory, kept between frames (one per thread)
    CvMemStorage* storage = cvCreateMemStorage(0);
    ~Storage() { cvReleaseMemStorage(&storage); }
  };
  thread_local Storage memory;
  cvClearMemStorage(memory.storage);
  CvMat image = cvMat(bordered);
  CvSeq* first = nullptr;
  cvFindContours(&image, memory.storage, &first, sizeof(CvContour), CV_RETR_TREE, CV_CHAIN_APPROX_NONE,
                 cvPoint(-1, -1));
  contours.clear();
  has_hole.clear();
  for (CvSeq* seq = first; seq != nullptr; seq = seq->h_next) {  // the top level: the outermost boundaries
    Contour c(static_cast<size_t>(seq->total));
    if (!c.empty()) cvCvtSeqToArray(seq, c.data(), CV_WHOLE_SEQ);
    contours.push_back(std::move(c));
    has_hole.push_back(seq->v_next != nullptr ? 1 : 0);
  }
}

void validate_binary(const cv::Mat& binary) {
  if (binary.empty()) throw std::invalid_argument("extract_objects: binary is empty");
  if (binary.type() != CV_8UC1) {
    throw std::invalid_argument("extract_objects: binary must be CV_8UC1 (8-bit, one channel)");
  }
}

// The objects inside the outermost boundaries of binary (whose non-zero pixels are the foreground).
std::vector<SegmentedObject> objects_of(const cv::Mat& binary, std::vector<Contour>& contours,
                                        const std::vector<uint8_t>& has_hole, const PostFilterParams& params) {
  const int count = static_cast<int>(contours.size());
  std::vector<cv::Rect> bboxes(contours.size());
  for (size_t i = 0; i < contours.size(); ++i) bboxes[i] = cv::boundingRect(contours[i]);
  // An object whose bbox no other object's bbox overlaps and which has no
  // hole is exactly the non-zero pixels of the binary inside its bbox; only
  // the others need their boundary filled. Sweep over bboxes sorted by x.
  std::vector<uint8_t> needs_fill(contours.size(), 0);
  std::vector<int> by_left(contours.size());
  for (int i = 0; i < count; ++i) by_left[static_cast<size_t>(i)] = i;
  std::sort(by_left.begin(), by_left.end(), [&bboxes](int a, int b) { return bboxes[a].x < bboxes[b].x; });
  for (size_t k = 0; k < by_left.size(); ++k) {
    const int i = by_left[k];
    if (has_hole[static_cast<size_t>(i)]) needs_fill[i] = 1;
    for (size_t m = k + 1; m < by_left.size() && bboxes[by_left[m]].x < bboxes[i].br().x; ++m) {
      const int j = by_left[m];
      if ((bboxes[i] & bboxes[j]).area() > 0) needs_fill[i] = needs_fill[j] = 1;
    }
  }

  std::vector<SegmentedObject> objects;
  objects.reserve(contours.size());
  std::vector<uint8_t> filled_buffer;    // reused: one small mask per object
  std::vector<Contour> one_contour(1);  // drawContours takes a list; avoids copying each contour
  for (int i = 0; i < count; ++i) {
    SegmentedObject object;
    object.bbox = bboxes[i];
    one_contour[0] = std::move(contours[i]);
    RegionSums sums;
    if (needs_fill[i]) {
      // Exact pixel count and centre of mass of the filled object: filling
      // the traced boundary reproduces the object's pixels plus its holes (a
      // polygon formula such as contourArea + perimeter / 2 + 1 is not exact
      // on one-pixel-thin parts).
      filled_buffer.assign(static_cast<size_t>(object.bbox.area()), 0);
      cv::Mat filled(object.bbox.size(), CV_8UC1, filled_buffer.data());
      cv::drawContours(filled, one_contour, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0,
                       -object.bbox.tl());
      sums = region_sums(filled);
    } else {
      sums = region_sums(binary(object.bbox));
    }
    object.area_px = static_cast<double>(sums.count);
    object.centroid_px = cv::Point2d(object.bbox.x + static_cast<double>(sums.sum_x) / sums.count,
                                     object.bbox.y + static_cast<double>(sums.sum_y) / sums.count);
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


}  // namespace

std::vector<SegmentedObject> extract_objects(const cv::Mat& binary, const PostFilterParams& params) {
  validate(params);
  validate_binary(binary);
  thread_local BorderedBinary copy;  // the tracer changes what it traces
  binary.copyTo(copy.frame(binary.size()));
  std::vector<Contour> contours;
  std::vector<uint8_t> has_hole;
  trace_outermost(copy.traced(), contours, has_hole);
  return objects_of(binary, contours, has_hole, params);
}

std::vector<SegmentedObject> extract_objects(BorderedBinary& binary, const PostFilterParams& params) {
  validate(params);
  cv::Mat& bordered = binary.traced();
  const cv::Mat frame = bordered(cv::Rect(1, 1, bordered.cols - 2, bordered.rows - 2));
  validate_binary(frame);
  std::vector<Contour> contours;
  std::vector<uint8_t> has_hole;
  trace_outermost(bordered, contours, has_hole);
  // The traced pixels keep their foreground (zero stays zero, the rest non-zero).
  return objects_of(frame, contours, has_hole, params);
}

}  // namespace rice
