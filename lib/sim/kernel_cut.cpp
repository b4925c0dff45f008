#include "kernel_cut.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "iso_contour.h"
#include "raster.h"
#include "sim_random.h"
#include "core/math_constants.h"

namespace rice::sim {

namespace {


// Share of the parent's width the jag's vertices spread over, either side of the axis.
constexpr double kJagSpanPerWidth = 0.6;

CutSpec draw_spec(const OutlineMeasure& parent, const CutParams& p, std::mt19937_64& rng) {
  CutSpec spec;
  spec.type = static_cast<BreakType>(uniform_int(rng, 0, 2));
  spec.fraction = uniform(rng, p.min_fraction, p.max_fraction);
  spec.keep_end0 = uniform01(rng) < 0.5;
  const double max_slant = p.max_slant_deg * kPi / 180.0;
  if (spec.type != BreakType::straight) spec.slant_rad = uniform(rng, -max_slant, max_slant);
  if (spec.type == BreakType::jagged) {
    const int n = uniform_int(rng, p.min_jag_vertices, p.max_jag_vertices);
    const double span = kJagSpanPerWidth * parent.width_px / std::max(parent.length_px, 1e-9);
    for (int i = 0; i < n; ++i) {
      // One draw per statement (the order of a call's arguments is
      // unspecified: target_render.cpp); d first keeps GCC's cuts.
      const double d = uniform(rng, -p.jag_amplitude_share, p.jag_amplitude_share);
      spec.jag.emplace_back(uniform(rng, -span, span), d);
    }
  }
  return spec;
}

}  // namespace

const char* to_string(BreakType type) {
  switch (type) {
    case BreakType::straight: return "straight";
    case BreakType::slanted: return "slanted";
    case BreakType::jagged: return "jagged";
  }
  return "unknown";
}

void validate(const CutParams& p) {
  if (!(p.min_fraction > 0.0 && p.min_fraction < p.max_fraction && p.max_fraction < 1.0))
    throw std::invalid_argument("CutParams: need 0 < min_fraction < max_fraction < 1");
  if (!(p.max_slant_deg >= 0.0 && p.max_slant_deg < 80.0))
    throw std::invalid_argument("CutParams.max_slant_deg must be in [0, 80)");
  if (p.min_jag_vertices < 0 || p.max_jag_vertices < p.min_jag_vertices || p.max_jag_vertices > 50)
    throw std::invalid_argument("CutParams: need 0 <= min_jag_vertices <= max_jag_vertices <= 50");
  if (!(p.jag_amplitude_share >= 0.0 && p.jag_amplitude_share <= 0.2))
    throw std::invalid_argument("CutParams.jag_amplitude_share must be in [0, 0.2]");
  if (!(p.broken_limit_share > p.min_fraction && p.broken_limit_share <= 1.0))
    throw std::invalid_argument("CutParams.broken_limit_share must be in (min_fraction, 1]");
  if (p.max_attempts < 1) throw std::invalid_argument("CutParams.max_attempts must be >= 1");
}

std::vector<cv::Point2d> kept_side(const OutlineMeasure& parent, const CutSpec& spec) {
  const double length = parent.length_px;
  const cv::Point2d kept_end = spec.keep_end0 ? parent.end0 : parent.end1;
  const cv::Point2d other_end = spec.keep_end0 ? parent.end1 : parent.end0;
  const cv::Point2d u = (other_end - kept_end) * (1.0 / std::max(length, 1e-9));  // towards the lost end
  const cv::Point2d across(-u.y, u.x);
  const cv::Point2d v = across * std::cos(spec.slant_rad) + u * std::sin(spec.slant_rad);  // the cut line
  const cv::Point2d crossing = kept_end + u * (spec.fraction * length);
  // The break as a polyline in s (along v), from far on one side to far on the other.
  std::vector<cv::Point2d> vertices = spec.jag;
  vertices.emplace_back(0.0, 0.0);
  std::sort(vertices.begin(), vertices.end(), [](const cv::Point2d& a, const cv::Point2d& b) { return a.x < b.x; });
  const double far = 3.0 * (length + parent.width_px + 2.0);
  std::vector<cv::Point2d> keep;
  keep.push_back(crossing - v * far - u * far);
  keep.push_back(crossing - v * far);
  for (const cv::Point2d& sd : vertices) keep.push_back(crossing + v * (sd.x * length) + u * (sd.y * length));
  keep.push_back(crossing + v * far);
  keep.push_back(crossing + v * far - u * far);
  return keep;
}

std::vector<cv::Point2d> cut_outline(const cv::Mat& parent_mask, const std::vector<cv::Point2d>& kept,
                                     double blur_sigma_px) {
  const int pad = blur_pad_px(blur_sigma_px);
  const double up = kCutOutlineUpsample;
  cv::Mat fine;
  cv::resize(blurred_mask(parent_mask, blur_sigma_px), fine, cv::Size(), up, up, cv::INTER_LINEAR);
  // Fine sample (X, Y) is at patch point ((X + 0.5) / up - pad, ...) (cv::resize's pixel-centre convention).
  std::vector<cv::Point2f> side;
  for (const cv::Point2d& p : kept) side.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  for (int y = 0; y < fine.rows; ++y) {
    float* row = fine.ptr<float>(y);
    for (int x = 0; x < fine.cols; ++x) {
      if (row[x] < 0.5f) continue;  // outside the parent: the minimum stays below the level
      const cv::Point2f at(static_cast<float>((x + 0.5) / up - pad), static_cast<float>((y + 0.5) / up - pad));
      const double inside_by = cv::pointPolygonTest(side, at, true);  // > 0 inside the kept side
      row[x] = std::min(row[x], static_cast<float>(0.5 + inside_by));
    }
  }
  std::vector<cv::Point2d> outline = largest_iso_contour(fine, 0.5);
  // The iso-contour's coordinates put fine sample X at X + 0.5.
  for (cv::Point2d& p : outline) p = p * (1.0 / up) - cv::Point2d(pad, pad);
  return outline;
}

cv::Mat cut_mask(const cv::Mat& mask, const OutlineMeasure& parent, const CutSpec& spec) {
  const std::vector<cv::Point2d> keep = kept_side(parent, spec);
  cv::Mat keep_mask = cv::Mat::zeros(mask.size(), CV_8UC1);
  fill_polygon(keep_mask, keep);
  cv::Mat piece;
  cv::bitwise_and(mask != 0, keep_mask * 255, piece);
  // A jagged break may leave crumbs: the piece is the largest part.
  cv::Mat labels, stats, centroids;
  const int parts = cv::connectedComponentsWithStats(piece, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < parts; ++i) {
    if (largest == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = i;
  }
  cv::Mat kept = cv::Mat::zeros(mask.size(), CV_8UC1);
  if (largest > 0) kept.setTo(255, labels == largest);
  return kept;
}

CutKernel cut_kernel(const PhotoKernel& parent, const CutParams& params, std::mt19937_64& rng,
                     const KernelPhotoParams& measure_params, double reference_length_px) {
  validate(params);
  CutKernel cut;
  cut.parent_length_px = parent.truth.length_px;
  const double limit_length_px =
      reference_length_px > 0.0 ? std::min(reference_length_px, cut.parent_length_px) : cut.parent_length_px;
  for (int attempt = 0; attempt <= params.max_attempts; ++attempt) {
    cut.spec = draw_spec(parent.truth, params, rng);
    // The last resort of a kernel hardly longer than wide: the shortest cut, straight.
    if (attempt == params.max_attempts) {
      cut.spec.type = BreakType::straight;
      cut.spec.slant_rad = 0.0;
      cut.spec.jag.clear();
      cut.spec.fraction = params.min_fraction;
    }
    cut.mask = cut_mask(parent.mask, parent.truth, cut.spec);
    cut.truth = measure_outline(cut_outline(parent.mask, kept_side(parent.truth, cut.spec),
                                            measure_params.outline_blur_sigma_px));
    if (cut.truth.length_px < params.broken_limit_share * limit_length_px) break;
  }
  return cut;
}

}  // namespace rice::sim
