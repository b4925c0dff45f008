#include "kernel_measure.h"

#include <cmath>
#include <stdexcept>

#include "length_measure.h"
#include "perimeter.h"
#include "principal_axis.h"

namespace rice {

KernelMeasure measure_kernel(ContourView contour, double area_px, const KernelMeasureParams& params) {
  if (!(params.pixels_per_mm > 0.0) || !std::isfinite(params.pixels_per_mm))
    throw std::invalid_argument("pixels_per_mm must be a finite number > 0");
  if (contour.empty()) throw std::invalid_argument("measure_kernel: the contour is empty");
  const AxisMeasure axis = parallel_principal_axis(contour);
  KernelMeasure m;
  if (params.definition == LengthDefinition::parallel_principal_axis) {
    m.length_mm = axis.length / params.pixels_per_mm;
    m.length_end0 = axis.length_end0;
    m.length_end1 = axis.length_end1;
  } else {
    const LengthMeasure length = measure_length(contour, params.definition);
    m.length_mm = length.length / params.pixels_per_mm;
    m.length_end0 = length.end0;
    m.length_end1 = length.end1;
  }
  m.width_mm = axis.width / params.pixels_per_mm;
  m.area_mm2 = area_px / (params.pixels_per_mm * params.pixels_per_mm);
  m.perimeter_mm = perimeter_px(contour) / params.pixels_per_mm;
  return m;
}

}  // namespace rice
