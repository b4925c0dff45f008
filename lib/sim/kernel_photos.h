// Real single-kernel photographs (one bright kernel on a dark background, as
// in the Koklu rice image set, docs/real-kernels.md) turned into kernel masks
// and grey patches at the photo's resolution, with each kernel's truth
// measured on a smooth outline of its own mask.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

// Unreadable or empty input: the message names the file or folder.
class KernelPhotoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct KernelPhotoParams {
  // Smallest kernel: below this the photo has no kernel (Koklu kernels at
  // about 26 px/mm are 2,000 to 9,000 px).
  double min_kernel_area_px = 300.0;
  // Fewer grey levels than this between the photo's darkest and brightest
  // pixel: no kernel (Otsu would split the noise of an empty photo).
  double min_contrast = 40.0;
  // A second object of at least this share of the largest's area makes the
  // photo ambiguous (more than one large object); smaller ones are dust.
  double second_object_share = 0.1;
  int patch_margin_px = 4;  // background pixels kept round the kernel in its patch
  // Smoothing of the 0/1 mask before its half-level iso-contour is taken as
  // the outline (truth definition A, measure_mask below).
  double outline_blur_sigma_px = 0.7;
};

// Measures of a closed outline, in the pixels of the photo (pixel (u, v)
// covers [u, u+1) x [v, v+1)).
struct OutlineMeasure {
  double length_px = 0.0;  // Feret diameter (longest caliper)
  double width_px = 0.0;   // caliper width perpendicular to the length
  double area_px = 0.0;    // area enclosed by the outline
  double angle_rad = 0.0;  // direction end0 -> end1 (atan2 of the image frame)
  cv::Point2d centroid_px;  // area centroid
  cv::Point2d end0, end1;   // the two outline points at the Feret distance
};

// Feret length and width (rotating calipers), area and centroid of a polygon.
OutlineMeasure measure_outline(const std::vector<cv::Point2d>& outline);

// The smooth outline of a binary mask (CV_8U, non-zero inside): truth
// definition A, the half-level iso-contour of the 0/1 mask blurred by a
// Gaussian of sigma blur_sigma_px. Across a straight edge it lies on the
// pixel boundary (no half-pixel bias); at the tips it rounds the staircase of
// pixel squares, whose convex hull would add corner points no frame shows
// (up to 0.7 px per tip on a diagonal kernel). The largest outline if the
// mask has several pieces; empty for an empty mask.
std::vector<cv::Point2d> mask_outline(const cv::Mat& mask, double blur_sigma_px);

// The field mask_outline takes its iso-contour of: the 0/1 mask (CV_32F)
// blurred by a Gaussian of blur_sigma_px, padded by blur_pad_px(blur_sigma_px)
// samples of background on every side (patch pixel (u, v) is sample
// (u + pad, v + pad)).
int blur_pad_px(double blur_sigma_px);
cv::Mat blurred_mask(const cv::Mat& mask, double blur_sigma_px);

// measure_outline(mask_outline(mask, params.outline_blur_sigma_px)).
OutlineMeasure measure_mask(const cv::Mat& mask, const KernelPhotoParams& params = {});

struct PhotoKernel {
  std::string file;  // the photo's path
  int variety = 0;   // index into KernelPhotoSet::varieties
  cv::Mat mask;      // CV_8U patch: 255 inside the kernel (its largest outer contour, filled)
  cv::Mat grey;      // CV_8U patch of the photo's grey levels, same size
  OutlineMeasure truth;   // definition A, in patch pixels
  double half_contrast_length_px = 0.0;  // definition B: Feret length of the grey iso-contour at half contrast
  double kernel_grey = 0.0;      // median grey level inside the mask
  double background_grey = 0.0;  // median grey level of the photo away from the kernel
};

struct SkippedPhoto {
  std::string file;
  std::string reason;  // "no kernel", "kernel touches the photo border", "more than one large object"
};

struct KernelPhotoSet {
  std::string folder;
  std::vector<std::string> varieties;  // sub-folder names, or the folder's own name
  std::vector<PhotoKernel> kernels;
  std::vector<SkippedPhoto> skipped;
};

// The kernel of one photo (converted to grey if in colour). Returns nothing,
// and sets skip_reason, for a photo with no kernel, a kernel touching the
// photo border or more than one large object.
std::optional<PhotoKernel> extract_kernel(const cv::Mat& photo, const KernelPhotoParams& params,
                                          std::string& skip_reason);

// Every photo of folder: its sub-folders are the varieties (a root such as
// data/koklu), or, without sub-folders holding photos, the folder itself is
// one variety. Files that are no image cv::imread knows (a README) are left
// out; photos are taken in name order. Throws KernelPhotoError naming the
// folder when it is missing, unreadable or holds no photo, or naming the file
// when a photo cannot be decoded; std::invalid_argument for invalid params.
KernelPhotoSet load_kernel_photos(const std::string& folder, const KernelPhotoParams& params = {});

}  // namespace rice::sim
