#include "length/kernel_measure.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

namespace {
// Boundary pixels of a filled axis-aligned w x h rectangle, traced clockwise.
Contour rectangle_boundary(int x0, int y0, int w, int h) {
  Contour c;
  for (int x = x0; x < x0 + w; ++x) c.emplace_back(x, y0);
  for (int y = y0 + 1; y < y0 + h; ++y) c.emplace_back(x0 + w - 1, y);
  for (int x = x0 + w - 2; x >= x0; --x) c.emplace_back(x, y0 + h - 1);
  for (int y = y0 + h - 2; y > y0; --y) c.emplace_back(x0, y);
  return c;
}
}  // namespace

TEST(KernelMeasure, RectangleInMillimetres) {
  // 72 x 24 pixels at 12 px/mm: 6 mm x 2 mm, 12 mm^2.
  const Contour c = rectangle_boundary(10, 20, 72, 24);
  KernelMeasureParams p;
  p.pixels_per_mm = 12.0;
  const KernelMeasure m = measure_kernel(c, 72.0 * 24.0, p);
  EXPECT_NEAR(m.length_mm, 6.0, 1e-9);
  EXPECT_NEAR(m.width_mm, 2.0, 1e-9);
  EXPECT_NEAR(m.area_mm2, 12.0, 1e-9);
  // The length line runs along the long side, through the centre.
  EXPECT_NEAR(std::abs(m.length_end1.x - m.length_end0.x), 72.0, 1.0);
  EXPECT_NEAR(m.length_end0.y, 20 + 11.5, 1e-6);
}

TEST(KernelMeasure, DefaultDefinitionIsParallelPrincipalAxis) {
  EXPECT_EQ(KernelMeasureParams{}.definition, LengthDefinition::parallel_principal_axis);
}

TEST(KernelMeasure, DefinitionChoosesTheLength) {
  // 72 x 24 pixels: the Feret diameter (rotating calipers) is the diagonal,
  // sqrt(72^2 + 24^2) px = 6.325 mm at 12 px/mm; the bounding box is 6 mm.
  const Contour c = rectangle_boundary(10, 20, 72, 24);
  KernelMeasureParams p;
  p.definition = LengthDefinition::rotating_calipers;
  const KernelMeasure feret = measure_kernel(c, 72.0 * 24.0, p);
  EXPECT_NEAR(feret.length_mm, std::hypot(72.0, 24.0) / 12.0, 1e-6);
  EXPECT_NEAR(cv::norm(feret.length_end1 - feret.length_end0), std::hypot(72.0, 24.0), 1e-4);
  EXPECT_NEAR(feret.width_mm, 2.0, 1e-9);  // the width stays the minor-axis extent
  p.definition = LengthDefinition::bounding_box;
  EXPECT_NEAR(measure_kernel(c, 72.0 * 24.0, p).length_mm, 6.0, 1e-9);
}

TEST(KernelMeasure, PerimeterInMillimetres) {
  // 2 (71 + 23) axial steps, 4 turns, plus pi (perimeter.h), over 12 px/mm.
  const KernelMeasure m = measure_kernel(rectangle_boundary(10, 20, 72, 24), 72.0 * 24.0, KernelMeasureParams{});
  EXPECT_NEAR(m.perimeter_mm, (0.980 * 188 - 0.091 * 4 + 3.14159265358979) / 12.0, 1e-9);
}

TEST(KernelMeasure, RejectsBadInput) {
  const Contour c = rectangle_boundary(0, 0, 5, 5);
  KernelMeasureParams p;
  p.pixels_per_mm = 0.0;
  EXPECT_THROW(measure_kernel(c, 25.0, p), std::invalid_argument);
  EXPECT_THROW(measure_kernel(Contour{}, 0.0, KernelMeasureParams{}), std::invalid_argument);
}
