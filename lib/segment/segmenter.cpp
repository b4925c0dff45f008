#include "segmenter.h"

#include <stdexcept>

#include "global_threshold.h"
#include "grey_binning.h"
#include "histogram.h"
#include "hybrid_hist.h"
#include "tile_histograms.h"

namespace rice {

namespace {

struct MethodName {
  SegmentMethod method;
  const char* nick;
  const char* thesis;
  const char* summary;
};

constexpr MethodName kMethodNames[] = {
    {SegmentMethod::naive, "naive", "NAIVETHRESH", "global threshold halfway between the class means"},
    {SegmentMethod::globalhist, "globalhist", "GLOBALHIST", "Otsu's global threshold"},
    {SegmentMethod::minerror, "minerror", "MINERRORTHRESH", "Kittler-Illingworth minimum-error threshold"},
    {SegmentMethod::hybridhist, "hybridhist", "HYBRIDHIST", "Otsu per tile, empty tiles background (§3.3.1)"},
    {SegmentMethod::smoothhybridhist, "smoothhybridhist", "SMOOTHHYBRIDHIST", "Otsu per tile, Gaussian-smoothed and interpolated (§3.3.1)"},
    {SegmentMethod::localvar, "localvar", "LOCALVAR", "Niblack local threshold (eq. 2.17)"},
    {SegmentMethod::localvarratio, "localvarratio", "LOCALVARRATIO", "Sauvola local threshold, integral images"},
    {SegmentMethod::log, "log", "EDGELOG", "Laplacian of Gaussian, edges filled"},
    {SegmentMethod::canny, "canny", "EDGECANNY", "Canny edges, closed and filled"},
};

const MethodName& name_of(SegmentMethod method) {
  for (const MethodName& n : kMethodNames) {
    if (n.method == method) return n;
  }
  throw std::invalid_argument("SegmentParams.method is not a SegmentMethod value");
}

void validate_frame(const cv::Mat& gray) {
  if (gray.empty()) throw std::invalid_argument("segment_frame: gray is empty");
  if (gray.type() != CV_8UC1 && gray.type() != CV_16UC1) {
    throw std::invalid_argument(
        "segment_frame: gray must be one channel of 8-bit (CV_8UC1) or 16-bit (CV_16UC1) grey levels");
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

const char* summary(SegmentMethod method) { return name_of(method).summary; }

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

namespace {

// The 8-bit path, and for 16-bit frames the methods on the binned frame
// (grey_binning.h): gray8 is the frame or its bins, levels (CV_32FC1, may be
// empty for an 8-bit frame) the 16-bit frame in bin units for the methods
// that need no histogram.
void segment_levels(const cv::Mat& gray8, const cv::Mat& levels, const SegmentParams& params, cv::Mat& binary) {
  switch (params.method) {
    case SegmentMethod::smoothhybridhist:
      segment_smooth_hybrid_hist(gray8, params.tiles, binary);
      return;
    case SegmentMethod::hybridhist:
      segment_hybrid_hist(gray8, params.tiles, binary);
      return;
    default:
      break;
  }

  // Every other method: the frame-level empty-image test first.
  const std::vector<Histogram256> histograms =
      compute_tile_histograms(gray8, tile_grid_size(gray8.size(), params.tiles));
  if (!any_tile_holds_foreground(histograms, params.tiles.peak_eta)) {
    binary.create(gray8.size(), CV_8UC1);
    binary.setTo(0);
    return;
  }
  // The local thresholds on the unrounded levels when there are any.
  const cv::Mat& fine = levels.empty() ? gray8 : levels;
  switch (params.method) {
    case SegmentMethod::naive:
      apply_global_threshold(gray8, intermeans_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::globalhist:
      apply_global_threshold(gray8, otsu_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::minerror:
      apply_global_threshold(gray8, minimum_error_threshold(sum_histograms(histograms)), binary);
      return;
    case SegmentMethod::localvar:
      segment_niblack(fine, params.local, binary);
      return;
    case SegmentMethod::localvarratio:
      segment_sauvola(fine, params.local, binary);
      return;
    case SegmentMethod::log:
      segment_log(gray8, params.edge, binary);  // on the bins, as canny (see segmenter.h)
      return;
    case SegmentMethod::canny:
      segment_canny(gray8, params.edge, binary);  // cv::Canny takes 8-bit images only
      return;
    case SegmentMethod::hybridhist:
    case SegmentMethod::smoothhybridhist:
      break;  // handled above
  }
}

}  // namespace

void segment_frame(const cv::Mat& gray, const SegmentParams& params, cv::Mat& binary) {
  validate_frame(gray);
  validate(params);
  if (gray.type() == CV_8UC1) {
    segment_levels(gray, cv::Mat(), params, binary);
    return;
  }
  // 16-bit: binned over the frame's occupied range (grey_binning.h); the
  // histogram methods' compare on the bins is their compare on the 16-bit
  // pixels at grey16_threshold.
  const GreyBinning binning = occupied_range_binning(gray);
  cv::Mat binned;
  bin_grey16(gray, binning, binned);
  cv::Mat levels;
  if (params.method == SegmentMethod::localvar || params.method == SegmentMethod::localvarratio) {
    grey16_in_bin_units(gray, binning, levels);
  }
  segment_levels(binned, levels, params, binary);
}

}  // namespace rice
