// Shared by the length, singles, tumbling and real subcommands of rice-eval:
// option parsing, sample moments, and simulated frames segmented by the
// default chain with each object matched to the simulator's truth.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../common/cli.h"

#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "sim/chute_sim.h"

namespace rice_eval {

// --name VALUE / --name=VALUE options; each setter throws std::invalid_argument.
struct EvalOption {
  const char* name;
  const char* metavar;  // nullptr for a flag
  const char* help;
  std::function<void(const std::string&)> set;
};

inline double parse_number(const std::string& name, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument("--" + name + ": '" + text + "' is not a number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return v;
}

inline long parse_count(const std::string& name, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi) {
    throw std::invalid_argument("--" + name + ": '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return v;
}

// The subcommand's options as the tools' one parser (tools/common/cli.h).
inline rice_cli::Options eval_cli(const std::vector<EvalOption>& options, const char* command) {
  rice_cli::Options cli(std::string("rice-eval ") + command + " [OPTION...]", "");
  cli.caller_prints_help();
  for (const EvalOption& o : options) cli.custom(o.name, o.metavar, o.set, o.help);
  return cli;
}

// Parses argv (argv[0] is the subcommand); returns false and prints the
// message on a bad argument; sets *help on --help / -h.
inline bool parse_eval_options(int argc, char** argv, const std::vector<EvalOption>& options, bool* help,
                               const char* command) {
  return eval_cli(options, command).parse(argc, argv, 1, nullptr, help) == 0;
}

inline void print_eval_options(const std::vector<EvalOption>& options) {
  std::printf("\n");
  eval_cli(options, "").print_options();
}

// Mean, standard deviation (n - 1), skewness and (Pearson, not excess) kurtosis.
struct SampleMoments {
  size_t n = 0;
  double mean = NAN, sd = NAN, skewness = NAN, kurtosis = NAN;
};

inline SampleMoments sample_moments(const std::vector<double>& x) {
  SampleMoments m;
  m.n = x.size();
  if (x.empty()) return m;
  double sum = 0.0;
  for (double v : x) sum += v;
  m.mean = sum / x.size();
  double m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (double v : x) {
    const double d = v - m.mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  const double n = static_cast<double>(x.size());
  m.sd = x.size() > 1 ? std::sqrt(m2 / (n - 1.0)) : NAN;
  if (m2 > 0.0) {
    m.skewness = (m3 / n) / std::pow(m2 / n, 1.5);
    m.kurtosis = (m4 / n) / ((m2 / n) * (m2 / n));
  }
  return m;
}

// Pixels whose centres lie inside the ellipse of semi-axes a, b (a along
// angle phi) centred at (cx, cy), in a mask whose pixel (0, 0) is at the
// origin and which reaches a pixel beyond the ellipse on the right and below.
inline cv::Mat raster_ellipse(double cx, double cy, double a, double b, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double hx = std::sqrt(a * a * c * c + b * b * s * s), hy = std::sqrt(a * a * s * s + b * b * c * c);
  const int cols = static_cast<int>(std::ceil(cx + hx)) + 2, rows = static_cast<int>(std::ceil(cy + hy)) + 2;
  cv::Mat mask = cv::Mat::zeros(rows, cols, CV_8UC1);
  const double qa = c * c / (a * a) + s * s / (b * b);
  const double qb = 2.0 * c * s * (1.0 / (a * a) - 1.0 / (b * b));
  const double qc = s * s / (a * a) + c * c / (b * b);
  for (int y = 0; y < rows; ++y) {
    const double dy = y - cy;
    const double disc = qb * qb * dy * dy - 4.0 * qa * (qc * dy * dy - 1.0);
    if (disc < 0.0) continue;
    const double root = std::sqrt(disc);
    const int x0 = std::max(0, static_cast<int>(std::ceil(cx + (-qb * dy - root) / (2.0 * qa))));
    const int x1 = std::min(cols - 1, static_cast<int>(std::floor(cx + (-qb * dy + root) / (2.0 * qa))));
    if (x1 >= x0) std::fill(mask.ptr<uint8_t>(y) + x0, mask.ptr<uint8_t>(y) + x1 + 1, uint8_t{255});
  }
  return mask;
}

// The same for a length x width rectangle, its length along phi.
inline cv::Mat raster_rectangle(double cx, double cy, double length, double width, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double hx = 0.5 * (length * std::abs(c) + width * std::abs(s));
  const double hy = 0.5 * (length * std::abs(s) + width * std::abs(c));
  const int cols = static_cast<int>(std::ceil(cx + hx)) + 2, rows = static_cast<int>(std::ceil(cy + hy)) + 2;
  cv::Mat mask = cv::Mat::zeros(rows, cols, CV_8UC1);
  for (int y = 0; y < rows; ++y) {
    uint8_t* row = mask.ptr<uint8_t>(y);
    for (int x = 0; x < cols; ++x) {
      const double u = (x - cx) * c + (y - cy) * s, v = -(x - cx) * s + (y - cy) * c;
      if (std::abs(u) <= 0.5 * length && std::abs(v) <= 0.5 * width) row[x] = 255;
    }
  }
  return mask;
}

// The outer contour (every boundary pixel) of the largest object of a mask;
// empty if none.
inline rice::Contour largest_contour(const cv::Mat& mask) {
  std::vector<rice::Contour> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  size_t best = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[best].size()) best = i;
  return contours.empty() ? rice::Contour{} : contours[best];
}

// One segmented object of a simulated frame and the truth kernels whose
// centroids fall inside it.
struct MatchedObject {
  rice::SegmentedObject object;
  std::vector<int> truth;  // indices into SimFrame::kernels
  // One truth kernel, single and complete in the simulator: the object is that kernel alone.
  bool truth_single(const rice::sim::SimFrame& frame) const {
    return truth.size() == 1 && frame.kernels[static_cast<size_t>(truth[0])].status == rice::sim::TruthStatus::single;
  }
};

// The thesis's post filters (§3.3.2: 100 and 2,500 px at its 12 px/mm) for
// a frame at pixels_per_mm: the same areas on the chute plane, in pixels at
// that scale (exactly 100 and 2,500 px at 12 px/mm). The thesis's experiments
// on the simulator use them; ricesegment's own limits are
// post_filter_params_in_px of PostFilterAreasMm2 (a clump limit of 40 mm²).
inline rice::PostFilterParams thesis_post_filters_at(double pixels_per_mm) {
  const double factor = (pixels_per_mm / 12.0) * (pixels_per_mm / 12.0);
  rice::PostFilterParams filters;
  filters.dust_area_px *= factor;
  filters.clump_area_px *= factor;
  return filters;
}

// The default segmentation (SMOOTHHYBRIDHIST, §3.3 post filters) of a frame,
// each object with the truth kernels whose centroids lie inside it. filters:
// the post filters' limits in pixels at the frame's scale
// (thesis_post_filters_at, or ricesegment's). There is no default: pixel
// limits hold at one scale only (the thesis's 2,500 px flag every whole
// kernel at 20 px/mm a clump).
inline std::vector<MatchedObject> segment_and_match(const rice::sim::SimFrame& frame,
                                                    const rice::PostFilterParams& filters) {
  cv::Mat binary;
  rice::segment_smooth_hybrid_hist(frame.image, rice::SmoothHybridHistParams{}, binary);
  std::vector<rice::SegmentedObject> objects = rice::extract_objects(binary, filters);
  std::vector<MatchedObject> matched;
  matched.reserve(objects.size());
  for (auto& o : objects) {
    MatchedObject m;
    m.object = std::move(o);
    for (size_t k = 0; k < frame.kernels.size(); ++k) {
      const cv::Point2d c = frame.kernels[k].centroid_px;
      if (!m.object.bbox.contains(cv::Point(static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y)))))
        continue;
      if (cv::pointPolygonTest(m.object.contour, cv::Point2f(static_cast<float>(c.x), static_cast<float>(c.y)),
                               false) >= 0)
        m.truth.push_back(static_cast<int>(k));
    }
    matched.push_back(std::move(m));
  }
  return matched;
}

}  // namespace rice_eval
