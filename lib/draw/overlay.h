// Diagnostic pictures of what the chain saw, as in the thesis's Fig. 6.1:
// each object tinted by its status (measured single, touching, clump, edge,
// dust) and, for measured singles, by head or broken; the measured length
// drawn as a line along the kernel; a corner legend with the latest batch
// figure and its interval. Drawing only: nothing here measures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../core/object.h"

namespace rice {

// Byte order of the four-channel output (the fourth byte is padding, 255).
enum class OverlayChannelOrder { bgrx, rgbx };

// What an object is drawn as; one colour each.
enum class OverlayCategory {
  head,      // measured single, head kernel
  broken,    // measured single, broken kernel
  single,    // single but not classified (riceclassify has not run)
  touching,  // two or more kernels (LWC, §4.2); Fig. 6.1: red
  clump,     // obvious clump by area (§3.3.2); Fig. 6.1: dark blue
  edge,      // touching the frame border; Fig. 6.1: light blue
  dust,      // smaller than a kernel fragment (§3.3.2)
  unknown,   // singles detection has not run
};
constexpr int kOverlayCategoryCount = 8;
const char* to_string(OverlayCategory category);

// The category of an object from its status and class.
OverlayCategory overlay_category(ObjectStatus status, GrainClass grain_class);

struct OverlayColour {
  uint8_t r = 0, g = 0, b = 0;
};
// 0xRRGGBB.
OverlayColour overlay_colour_from_rgb(uint32_t rgb);

struct OverlayObject {
  OverlayCategory category = OverlayCategory::unknown;
  ContourView contour;  // outer boundary, pixel coordinates (not owned)
  bool has_length_line = false;
  cv::Point2d length_from, length_to;  // the measured length, pixel coordinates
};

// The figures of the corner legend, as ricebatch last reported them; the
// overlay draws them and computes none.
struct OverlayLegend {
  bool has_batch = false;            // a batch has been reported
  uint64_t batch = 0;                // index of that batch (0-based)
  uint64_t kernels = 0;              // measured kernels in it
  double broken_pct = 0.0;           // broken % by count
  double ci95_half_width = 0.0;      // its 95 % half-width (§4.1)
  bool partial = false;              // the batch closed early (end of stream)
  uint64_t kernels_in_progress = 0;  // measured kernels of the batch now filling
  std::string warnings;              // that batch's warning codes ("mixed_lot, few_singles"); empty: none
};

struct OverlayStyle {
  // Indexed by OverlayCategory. Fig. 6.1's colours where it has them (touching
  // red, clump dark blue, edge light blue); heads green, broken orange.
  OverlayColour colours[kOverlayCategoryCount] = {
      {40, 220, 40},    // head
      {255, 140, 0},    // broken
      {255, 255, 255},  // single, unclassified
      {230, 30, 30},    // touching
      {30, 30, 200},    // clump
      {110, 190, 255},  // edge
      {130, 130, 130},  // dust
      {200, 200, 200},  // unknown
  };
  OverlayColour length_line = {255, 255, 0};  // Fig. 6.1 draws it green; yellow stands out from green heads
  int line_width_px = 2;                      // outline and length line, 1..32
  bool fill = true;                           // tint the object's pixels, not only its outline
  bool legend = true;
};

// Grey frame (CV_8UC1, or CV_16UC1 with significant_bits in 9..16) to the
// four-channel output image (CV_8UC4, any stride), grey in each colour byte.
// Throws std::invalid_argument on a type or size mismatch.
void render_grey_background(const cv::Mat& grey, cv::Mat& out, OverlayChannelOrder order, int significant_bits = 8);

// Draws the objects and the legend onto out (CV_8UC4, as made by
// render_grey_background). Throws std::invalid_argument for a wrong image type
// or a line width outside 1..32.
void draw_overlay(cv::Mat& out, OverlayChannelOrder order, const std::vector<OverlayObject>& objects,
                  const OverlayLegend& legend, const OverlayStyle& style);

// The legend's text lines (without the colour key), e.g.
// "batch 3: 12.40 % broken +/- 1.34 (2000 kernels)", and "warnings: ..."
// when the batch had any (docs/reports.md lists the codes).
std::vector<std::string> overlay_legend_lines(const OverlayLegend& legend);

}  // namespace rice
