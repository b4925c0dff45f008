#include "contour_signature.h"

#include <stdexcept>

#include "signature_start.h"

namespace rice {

std::vector<double> centroid_contour_distance(const std::vector<cv::Point2d>& contour_mm, int n) {
  if (n < 2) throw std::invalid_argument("centroid_contour_distance: n must be at least 2");
  const OrientedContour c = orient_contour(contour_mm);
  std::vector<double> ccdc;
  ccdc.reserve(static_cast<size_t>(n));
  double sum = 0.0;
  for (const cv::Point2d& p : resample_contour(c, n)) {
    ccdc.push_back(cv::norm(p - c.centroid));  // eq. 2.26
    sum += ccdc.back();
  }
  if (!(sum > 0.0)) throw std::invalid_argument("centroid_contour_distance: every contour point is at the centroid");
  for (double& v : ccdc) v /= sum;  // eq. 2.27
  return ccdc;
}

std::vector<double> contour_velocity(const std::vector<double>& ccdc) {
  if (ccdc.size() < 2) throw std::invalid_argument("contour_velocity: the CCDC needs at least 2 elements");
  std::vector<double> vel(ccdc.size());
  for (size_t i = 0; i < ccdc.size(); ++i) vel[i] = ccdc[(i + 1) % ccdc.size()] - ccdc[i];
  return vel;
}

}  // namespace rice
