#include "segmenter.h"

#include <stdexcept>

#include "global_threshold.h"
#include "histogram.h"
#include "hybrid_hist.h"
#include "tile_histograms.h"

namespace rice {

namespace {

struct MethodName {
  SegmentMethod method;
  const char* nick;
  const char* thesis;
};

constexpr MethodName kMethodNames[] = {
    {SegmentMethod::naive, "naive", "NAIVETHRESH"},
    {SegmentMethod::globalhist, "globalhist", "GLOBALHIST"},
    {SegmentMethod::minerror, "minerror", "MINERRORTHRESH"},
    {SegmentMethod::hybridhist, "hybridhist", "HYBRIDHIST"},
    {SegmentMethod::smoothhybridhist, "smoothhybridhist", "SMOOTHHYBRIDHIST"},
    {SegmentMethod::localvar, "localvar", "LOCALVAR"},
    {SegmentMethod::localvarratio, "localvarratio", "LOCALVARRATIO"},
    {SegmentMethod::log, "log", "EDGELOG"},
    {SegmentMethod::canny, "canny", "EDGECANNY"},
};

const MethodName& name_of(SegmentMethod method) {
  for (const MethodName& n : kMethodNames) {
    if (n.method == method) return n;
  }
  throw std::invalid_argument("SegmentParams.method is not a SegmentMethod value");
}

void validate_frame(const cv::Mat& gray) {
  if (gray.empty()) throw std::invalid_argument("segment_frame: gray is empty");
  if (gray.type() != CV_8UC1) {
    throw std::invalid_argument("segment_frame: gray must be CV_8UC1 (8-bit, one channel)");
  }
}

// binary = gray > threshold, all background for a threshold of -1 (no split).
void apply_global_threshold(const cv::Mat& gray, int threshold, cv::Mat& binary) {
  if (threshold < 0) {
    binary.create(gray.size(), CV_8UC1);
    binary.setTo(0);
    return;
  }
  cv::compare(gray, threshold, binary, cv::CMP_GT);
}

}  // namespace

const std::vector<SegmentMethod>& all_segment_methods() {
  static const std::vector<SegmentMethod> methods = [] {
    std::vector<SegmentMethod> m;
    for (const MethodName& n : kMethodNames) m.push_back(n.method);
    return m;
  }();
  return methods;
}

const char* to_string(SegmentMethod method) { return name_of(method).nick; }

const char* thesis_name(SegmentMethod method) { return name_of(method).thesis; }

SegmentMethod parse_segment_method(const std::string& name) {
  std::string valid;
  for (const MethodName& n : kMethodNames) {
    if (name == n.nick) return n.method;
    valid += std::string(valid.empty() ? "" : ", ") + n.nick;
  }
  throw std::invalid_argument("unknown segmentation method '" + name + "' (valid: " + valid + ")");
}

void validate(const SegmentParams& params) {
  name_of(params.method);
  tile_grid_size(cv::Size(1, 1), params.tiles);  // validates the tile parameters
  validate(params.local);
  validate(params.edge);
}

void segment_frame(const cv::Mat& gray, const SegmentParams& params, cv::Mat& binary) {
  validate_frame(gray);
  validate(params);
  switch (params.method) {
    case SegmentMethod::smoothhybridhist:
      segment_smooth_hybrid_hist(gray, params.tiles, binary);
      return;
    case SegmentMethod::hybridhist:
      segment_hybrid_hist(gray, params.tiles, binary);
      return;
    default:
      break;
  }

  // Every other method: the frame-level empty-image test first.
  const std::vector<Histogram256> histograms = compute_tile_histograms(gray, tile_grid_size(gray.size(), params.tiles));
  if (!any_tile_has_two_peaks(histograms, params.tiles.peak_eta)) {
    binary.create(gray.size(), CV_8UC1);
    binary.setTo(0);
    return;
  }
  switch (params.method) {
    case SegmentMethod::naive:
      apply_global_threshold(gray, intermeans_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::globalhist:
      apply_global_threshold(gray, otsu_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::minerror:
      apply_global_threshold(gray, minimum_error_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::localvar:
      segment_niblack(gray, params.local, binary);
      return;
    case SegmentMethod::localvarratio:
      segment_sauvola(gray, params.local, binary);
      return;
    case SegmentMethod::log:
      segment_log(gray, params.edge, binary);
      return;
    case SegmentMethod::canny:
      segment_canny(gray, params.edge, binary);
      return;
    case SegmentMethod::hybridhist:
    case SegmentMethod::smoothhybridhist:
      break;  // handled above
  }
}

}  // namespace rice
