// Real-kernel scene: chute frames composed from photographed kernels
// (kernel_photos.h) instead of the synthetic outline model, rotated and
// placed at random, some cut into broken pieces (kernel_cut.h), varieties
// blended in given shares; the frame's lighting, dust and noise, and the
// touching and edge status, are those of the synthetic scene (chute_frame.h).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "chute_sim.h"
#include "kernel_cut.h"
#include "kernel_photos.h"

namespace rice::sim {

class ChuteFrame;

struct RealSceneParams {
  // The frame: width, height, pixels_per_mm (frame scale), coverage,
  // broken_fraction, illumination_gradient, dust, noise, background_level,
  // kernel_level (the photos' median kernel grey is mapped to it),
  // supersample, render_truth_mask. The synthetic kernel shape (head_*,
  // broken_*_fraction), tumbling and lens fields are not used.
  SimParams frame;
  // Photo scale, photo pixels per mm. Koklu set: 26 px/mm, from the median
  // Basmati Feret length against published milled Basmati lengths
  // (docs/real-kernels.md, "The scene").
  double kernels_pixels_per_mm = 26.0;
  // Shares of the varieties, "Basmati:0.5,Karacadag:0.5" (normalised to sum
  // 1; varieties not named are left out). Empty: every variety equally.
  std::string blend;
  CutParams cut;               // how broken kernels are cut
  KernelPhotoParams measure;   // outline definition of the cut pieces' truth
  // How a kernel's outline is drawn. true: as the photo shows it, its grey
  // levels up to photo_rim_px beyond the mask (the camera's mixed pixels and
  // faint halo round the kernel), each photo pixel covered by the kernel in
  // proportion to its grey over the photo's background; a break stays as
  // sharp as the cut. false: the photo's grey times its 0/1 mask (the first
  // design: every mask pixel fully covered, nothing beyond the mask), which
  // reads whole kernels 0.005-0.008 mm shorter at 12 px/mm
  // (docs/real-kernels.md). Either way the 0/1 mask alone decides the
  // footprint, touching and the frame edge, so the truth is the same.
  bool photo_rim = true;
  int photo_rim_px = 4;  // photo pixels beyond the mask (the patch's own margin, patch_margin_px)
  // Kernels in one layer on the glass (contact_placement.h). true: a kernel
  // whose body would overlap one placed before it is slid, in whole frame
  // pixels, away from it until the two touch (kernels on a chute touch; they
  // do not lie on each other), and the centres' density is coverage / the
  // mean kernel area (the union of kernels that never overlap covers their
  // summed area). false: the boolean model, centres placed independently and
  // kernels drawn over each other where they fall (the brighter wins), as the
  // synthetic scene does; its density -ln(1 - coverage) / the mean area.
  bool monolayer = true;
};

// Shares per variety of varieties (summing to 1) from a blend spec. Throws
// std::invalid_argument naming an unknown variety or a malformed share.
std::vector<double> parse_blend(const std::string& spec, const std::vector<std::string>& varieties);

// What each photo pixel holds of a kernel drawn in a frame: its share
// (coverage, 0..1) and its light premultiplied by that share, the photo's
// median kernel grey mapped to level. mask: the kernel drawn (photo.mask, or
// a cut piece's mask), CV_8U non-zero inside; keep: the kept side of the
// break at the photo's resolution, CV_8U non-zero kept (empty: uncut).
// photo_rim (RealSceneParams::photo_rim): within rim_px of the mask (and on
// the kept side, leaving out the parent's pixels not in mask) the share is
// the photo grey's excess over
// photo.background_grey as a share of the kernel's median excess, clamped to
// [0, 1], and 1 on the mask's interior (its pixels not on its boundary); the
// light is that excess, unclamped, times level. Otherwise the share is the
// 0/1 mask and the light photo.grey * level / photo.kernel_grey * mask.
// share and light are CV_32F of the photo patch's size.
void photo_share_and_light(const PhotoKernel& photo, const cv::Mat& mask, const cv::Mat& keep, double level,
                           bool photo_rim, int rim_px, cv::Mat& share, cv::Mat& light);

// Deterministic per seed: the same (photos, params, seed) gives the same frames.
// Truth in mm comes from the photo masks at photo resolution divided by
// kernels_pixels_per_mm, whatever the frame scale; ids count every kernel
// drawn (in view or not), so the same seed at another frame scale gives the
// same kernels under the same ids.
class RealKernelScene {
 public:
  // Throws std::invalid_argument naming the offending parameter, or when
  // photos holds no kernel of a variety with a share.
  RealKernelScene(std::shared_ptr<const KernelPhotoSet> photos, const RealSceneParams& params, uint64_t seed);
  ~RealKernelScene();
  SimFrame next_frame();
  const RealSceneParams& params() const { return params_; }
  const std::vector<std::string>& varieties() const { return photos_->varieties; }
  const std::vector<double>& variety_shares() const { return shares_; }
  // The median truth length of each variety's photo kernels, mm: the head
  // length of the standards' definition. A kernel's truth is broken when it
  // is shorter than 3/4 of its variety's (cut pieces always are; a photo of
  // a short, chipped kernel may be too).
  const std::vector<double>& variety_head_length_mm() const { return head_length_mm_; }

 private:
  std::shared_ptr<const KernelPhotoSet> photos_;
  RealSceneParams params_;
  std::mt19937_64 rng_;        // the kernels
  std::mt19937_64 frame_rng_;  // dust and noise
  std::unique_ptr<ChuteFrame> frame_;
  std::vector<double> shares_;
  std::vector<double> head_length_mm_;  // per variety
  std::vector<std::vector<int>> kernels_of_variety_;  // indices into photos_->kernels
  double kernel_density_px_ = 0.0;  // kernel centres per frame pixel
  double margin_mm_ = 0.0;          // centres are placed this far beyond the frame
  double longest_px_ = 0.0;         // the longest kernel of the blend, frame pixels
  uint64_t frame_index_ = 0;
  int next_kernel_id_ = 0;
};

}  // namespace rice::sim
