// The millimetre measures of one single kernel, as ricelength reports them.
//
// §3.0.1: the chain calibrates the contour, not the image. The kernel's
// boundary points are mapped to millimetres through a Calibration (a uniform
// scale when none is fitted) and every measure is taken there.
#pragma once

#include <opencv2/core.hpp>

#include "../calib/calibration.h"
#include "../core/object.h"
#include "length_definition.h"
#include "plane_outline.h"
#include "subpixel_edge.h"

namespace rice {

struct KernelMeasureParams {
  double pixels_per_mm = kDefaultPixelsPerMm;  // uniform scale for the overloads without a Calibration
  // ROTATINGCALIPERS (the Feret length, what a caliper measures): with the
  // sub-pixel boundary the only definition within issue #6's 0.03 mm on head
  // AND broken simulated kernels (docs/length.md, `rice-eval length`).
  // §3.4 recommends PARALLELPRINCIPALAXIS (Tables 3.10-3.12); on our kernels it
  // is as good on heads (+0.009 mm) but reads fragments with slanted breaks
  // 0.11 mm short, its axis not being their Feret direction.
  LengthDefinition definition = LengthDefinition::rotating_calipers;
  // What the boundary is, for the overload that has the grey frame: the
  // sub-pixel edge is the default because with it the simulated kernels meet
  // the length acceptance of issue #6 (docs/length.md: the pixel-square model
  // reads head kernels +0.06..0.07 mm long). The overloads without a frame
  // can only measure pixel squares.
  BoundaryModel boundary = BoundaryModel::subpixel;
  SubpixelEdgeParams edge;  // the sub-pixel edge search (subpixel_edge.h)
  // Corner restoration's side lines (edge.corner_side_points, pixels) cover
  // at most this much of the kernel's outline: at a coarse scale they hold
  // fewer points, down to 4 (corner_side_points_at). A kernel's side next to
  // a break curves in millimetres, so a side line of a fixed number of pixels
  // reaches round the curve at low scales and the corner is left cut: at
  // 8 px/mm six points (0.75 mm) found half the real-kernel break corners
  // "not straight" (docs/real-kernels.md, "Length on real outlines"). 0.5 mm
  // is what six points cover at 12 px/mm, the scale the corner test was
  // designed and measured at, so nothing changes there or above (11 px/mm and
  // finer keep corner_side_points). 0: always corner_side_points.
  double corner_side_max_mm = 0.5;
};

// The number of points in each of restore_corners' side lines for a kernel
// seen at pixels_per_mm: side_points (SubpixelEdgeParams::corner_side_points),
// or fewer where side_points pixels would cover more than max_side_mm,
// round(max_side_mm * pixels_per_mm) but at least 4 (two points in each half
// of the straightness test). max_side_mm <= 0: side_points. Never more than
// side_points.
int corner_side_points_at(double pixels_per_mm, int side_points, double max_side_mm);

struct KernelMeasure {
  double length_mm = not_measured();     // by params.definition (§2.4)
  double width_mm = not_measured();      // extent along the minor axis of the ellipse of inertia
  double area_mm2 = not_measured();      // eq. 4.13: the sum of the object's calibrated pixel areas
  double perimeter_mm = not_measured();  // outline length (perimeter.h)
  cv::Point2d length_end0;               // the length line, image pixels (mapped back from mm, plane_outline.h)
  cv::Point2d length_end1;
};

// Pixel squares at the uniform scale params.pixels_per_mm: the same as the
// overload below with Calibration::uniform(params.pixels_per_mm).
// params.boundary is not used (there is no frame to find the edge in).
// Throws std::invalid_argument for a non-positive scale or an empty contour.
KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params);

// Pixel squares through a calibration: the boundary pixel centres mapped to
// mm by calibration.to_mm, each pixel square to the parallelogram spanned by
// J e_x, J e_y (J = calibration.jacobian at the kernel's centroid), whose
// extent along a unit direction d, |d.J e_x| + |d.J e_y|, takes the place of
// |cos| + |sin| (plane_outline.h). params.pixels_per_mm and params.boundary
// are not used. area_mm2 = eq. 4.13 over area_px pixels: area_px times the
// mean pixel area over the region (calibration.pixel_area_mm2 at the four
// points centroid +- sqrt(2 lambda_i) v_i of the region's principal axes,
// exact for a pixel area varying quadratically over the kernel; for lens
// distortion within 1e-6 of the sum over every pixel, tests/lib/test_kernel_measure.cpp).
KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params,
                             const Calibration& calibration);

// With the grey frame (CV_8UC1 or CV_16UC1, the frame the contour was
// segmented from, in the same image coordinates) and params.boundary:
// subpixel refines the boundary to the edge (subpixel_edge.h), maps the
// refined points to mm and measures them with no cell extent (the polygon's
// moments give the axes; the perimeter is the polygon's length);
// pixel_squares is the overload above. area_mm2 is eq. 4.13 in both.
KernelMeasure measure_kernel(const cv::Mat& gray, ContourView contour, double area_px,
                             const KernelMeasureParams& params, const Calibration& calibration);

// The same at the uniform scale params.pixels_per_mm: what ricelength measures
// without ricecalib upstream. Throws std::invalid_argument for a non-positive scale.
KernelMeasure measure_kernel(const cv::Mat& gray, ContourView contour, double area_px,
                             const KernelMeasureParams& params);

}  // namespace rice
