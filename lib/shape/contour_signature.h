// Centroid contour distance curve (CCDC, eq. 2.24-2.27) and its first
// derivative, the velocity representation (VEL, §2.6.1), of a kernel outline.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace rice {

// CCDC of a closed contour (in mm, from contour_in_mm) with n elements: the
// contour is resampled by linear interpolation at n points spaced
// perimeter / n apart along it, the first at the start point of
// orient_contour (resample_contour); element i is the distance of point i
// from the centroid of the original contour points (eq. 2.24-2.26); the
// curve is divided by its sum (eq. 2.27) so that it does not depend on scale.
// (Interpolating the points rather than the distances keeps the curve exact
// for a polygon given by its vertices only.) Throws std::invalid_argument
// for n < 2 or a contour orient_contour refuses.
std::vector<double> centroid_contour_distance(const std::vector<cv::Point2d>& contour_mm, int n);

// VEL: the first difference of a CCDC taken around the closed contour,
// vel[i] = ccdc[(i + 1) % n] - ccdc[i], so it has n elements that sum to 0.
// Throws std::invalid_argument for fewer than 2 elements.
std::vector<double> contour_velocity(const std::vector<double>& ccdc);

}  // namespace rice
