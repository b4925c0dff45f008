// Kernel shape model of the chute simulator: the outline of a head kernel or a
// broken fragment as a polygon in mm, and the exact polygon measures (Feret
// length and width, area, centroid) the simulator's ground truth is made of.
#pragma once

#include <random>
#include <vector>

#include <opencv2/core.hpp>

namespace rice::sim {

// Closed polygon (the last vertex joins the first), in mm. The outlines made
// here run counter-clockwise in a y-up frame (positive shoelace area).
using Outline = std::vector<cv::Point2d>;

// Shape of a head kernel. The body is a superellipse-like profile: the half
// width at axial position x is b * sqrt(1 - |x/a|^p), so p = 2 is an ellipse
// and larger p gives straighter sides and blunter ends. The two ends take
// different p, the two sides different half widths, and the germ end is
// bevelled towards the dorsal side, as a milled long-grain kernel is. The
// defaults are chosen by eye (the thesis gives no outline model): they fill
// 0.81 of the L x W box, against pi/4 = 0.785 for an ellipse.
struct HeadShape {
  double blunt_end_exponent = 2.8;  // p of the +x (apical, blunt) end
  double germ_end_exponent = 2.3;   // p of the -x (germ, slightly pointed) end
  double dorsal_bulge = 0.06;       // dorsal (+y) half width is (1 + bulge) times the ventral one
  double germ_bevel = 0.2;          // the germ tip sits this share of the half width towards +y
  int vertex_count = 240;           // vertices, evenly spaced along the outline
};

// Outline of a head kernel whose Feret (longest caliper) length is length_mm,
// along x, with the blunt end at +x, and whose caliper width perpendicular to
// it is width_mm; centred on its centroid. Convex. Throws
// std::invalid_argument unless 0 < width_mm < length_mm and the shape is valid.
Outline head_outline(double length_mm, double width_mm, const HeadShape& shape = {});

// How a head kernel breaks.
struct FragmentSpec {
  // Feret length of the fragment / Feret length of the head kernel, in (0, 1).
  double length_fraction = 0.5;
  // Share of the missing length lost at the germ end: 1 gives an end piece
  // that keeps the blunt end, 0 one that keeps the germ end, anything between
  // a middle piece broken at both ends.
  double germ_side_share = 1.0;
  double germ_cut_tilt_rad = 0.0;   // tilt of the germ-side cut from perpendicular to the axis
  double blunt_cut_tilt_rad = 0.0;  // tilt of the blunt-side cut
  double cut_roughness_mm = 0.0;    // peak amplitude of the jagged broken surface
};

struct Fragment {
  Outline outline;  // in the head kernel's frame (axis along x), centred on its centroid
  std::vector<int> cut_corners;  // vertices where a cut meets the unbroken outline (2 per cut)
};

// A fragment of head_outline(head_length_mm, head_width_mm, shape) whose Feret
// length is spec.length_fraction * head_length_mm (to 1e-9 mm): the kernel is
// cut by straight lines tilted from the perpendicular to its axis, so each
// broken end meets the sides in sharp corners; the cut edge is jagged by at
// most spec.cut_roughness_mm (drawn from rng, which is not used when the
// roughness is 0). A short fragment of a wide kernel may be wider than long:
// its Feret direction then runs across the kernel's axis. Throws
// std::invalid_argument for an invalid spec.
Fragment broken_outline(double head_length_mm, double head_width_mm, const FragmentSpec& spec,
                        std::mt19937_64& rng, const HeadShape& shape = {});

// Longest caliper of a point set and the caliper width perpendicular to it.
struct FeretMeasure {
  double length = 0.0;     // max distance between two points (the Feret diameter)
  double width = 0.0;      // extent perpendicular to the length direction
  double angle_rad = 0.0;  // direction of end0 -> end1, atan2 convention of the input frame
  cv::Point2d end0;        // the two points at the Feret distance
  cv::Point2d end1;
};

// Exact Feret length and width by rotating calipers over the convex hull.
// Fewer than two distinct points give length 0.
FeretMeasure feret_measure(const std::vector<cv::Point2d>& points);

// Convex hull (cv::convexHull), counter-clockwise in a y-up frame, without
// collinear or repeated points; its vertices are the input's double points.
std::vector<cv::Point2d> convex_hull(const std::vector<cv::Point2d>& points);

// Shoelace area of a simple polygon, always >= 0.
double polygon_area(const Outline& polygon);

// Area centroid of a simple polygon; the vertex mean for a degenerate one.
cv::Point2d polygon_centroid(const Outline& polygon);

}  // namespace rice::sim
