#include "brown_model.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <string>

namespace rice {

BrownModel::BrownModel(cv::Matx33d camera, std::array<double, 5> distortion, cv::Matx33d plane_from_normalised,
                       int inverse_iterations)
    : camera_(camera),
      distortion_(distortion),
      plane_from_normalised_(plane_from_normalised),
      iterations_(inverse_iterations) {
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(camera_.val[i]) || !std::isfinite(plane_from_normalised_.val[i]))
      throw std::invalid_argument("BDM: camera matrix and plane homography must be finite");
  for (double d : distortion_)
    if (!std::isfinite(d)) throw std::invalid_argument("BDM: distortion coefficients must be finite");
  if (!(camera_(0, 0) > 0) || !(camera_(1, 1) > 0)) throw std::invalid_argument("BDM: focal lengths must be > 0");
  // Each point's inverse runs this many iterations: a file asking for 2^31 would stall the stream.
  if (iterations_ < 1 || iterations_ > kMaxInverseIterations)
    throw std::invalid_argument("BDM: inverse_iterations must be in [1, " + std::to_string(kMaxInverseIterations) +
                                "]");
}

BrownModel BrownModel::fit(const TargetDetection& detection, const BrownFitParams& params, double* rms) {
  if (detection.points.size() < 20)
    throw std::invalid_argument("BDM needs at least 20 control points (got " + std::to_string(detection.points.size()) +
                                ")");
  std::vector<std::vector<cv::Point3f>> object(1);
  std::vector<std::vector<cv::Point2f>> image(1);
  // World coordinates are the lattice from the dot nearest the centre: small,
  // float keeps 1e-5 mm.
  for (const auto& c : detection.points) {
    object[0].emplace_back(static_cast<float>(c.world_mm.x), static_cast<float>(c.world_mm.y), 0.0f);
    image[0].emplace_back(static_cast<float>(c.image_px.x), static_cast<float>(c.image_px.y));
  }
  const cv::Size size = detection.image_size;
  const double f = params.focal_px > 0 ? params.focal_px : std::max(size.width, size.height);
  cv::Mat k = (cv::Mat_<double>(3, 3) << f, 0, 0.5 * (size.width - 1), 0, f, 0.5 * (size.height - 1), 0, 0, 1);
  cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_FOCAL_LENGTH | cv::CALIB_FIX_ASPECT_RATIO;
  if (params.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  double error = 0;
  try {
    error = cv::calibrateCamera(object, image, size, k, dist, rvecs, tvecs, flags,
                                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("BDM: cv::calibrateCamera failed: ") + e.what());
  }
  if (rms) *rms = error;
  cv::Matx33d r;
  cv::Rodrigues(rvecs[0], r);
  const cv::Vec3d t(tvecs[0].ptr<double>());
  const cv::Matx33d h(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
  const std::array<double, 5> d{dist.at<double>(0), dist.at<double>(1), dist.at<double>(2), dist.at<double>(3),
                                dist.at<double>(4)};
  return BrownModel(cv::Matx33d(k.ptr<double>()), d, h.inv(), params.inverse_iterations);
}

cv::Point2d BrownModel::to_mm(cv::Point2d px) const {
  const double k1 = distortion_[0], k2 = distortion_[1], p1 = distortion_[2], p2 = distortion_[3], k3 = distortion_[4];
  // x'', y'': the distorted normalised coordinates (eq. 2.6, 2.7 inverted).
  const double xd = (px.x - camera_(0, 2)) / camera_(0, 0);
  const double yd = (px.y - camera_(1, 2)) / camera_(1, 1);
  double x = xd, y = yd;
  for (int i = 0; i < iterations_; ++i) {  // eq. 2.10, 2.11
    const double r2 = x * x + y * y;
    const double radial = 1 + ((k3 * r2 + k2) * r2 + k1) * r2;
    const double nx = (xd - 2 * p1 * x * y - p2 * (r2 + 2 * x * x)) / radial;
    const double ny = (yd - p1 * (r2 + 2 * y * y) - 2 * p2 * x * y) / radial;
    x = nx, y = ny;
  }
  const cv::Vec3d w = plane_from_normalised_ * cv::Vec3d(x, y, 1.0);
  return {w[0] / w[2], w[1] / w[2]};
}

}  // namespace rice
