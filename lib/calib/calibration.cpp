#include "calibration.h"

#include <cmath>

namespace rice {

namespace {

class UniformScale final : public PlaneModel {
 public:
  explicit UniformScale(double pixels_per_mm) : mm_per_px_(1.0 / pixels_per_mm) {}
  CalibrationMethod method() const override { return CalibrationMethod::uniform; }
  cv::Point2d to_mm(cv::Point2d px) const override { return px * mm_per_px_; }
  cv::Matx22d jacobian(cv::Point2d) const override { return cv::Matx22d(mm_per_px_, 0, 0, mm_per_px_); }

 private:
  double mm_per_px_;
};

struct MethodName {
  CalibrationMethod method;
  const char* nick;
  const char* thesis;
};

constexpr MethodName kMethodNames[] = {
    {CalibrationMethod::uniform, "uniform", "UNCALIBRATED"},
    {CalibrationMethod::prm, "prm", "PRM"},
    {CalibrationMethod::lse, "lse", "LSE"},
    {CalibrationMethod::slse, "slse", "SLSE"},
    {CalibrationMethod::bdm, "bdm", "BDM"},
};

}  // namespace

const char* to_string(CalibrationMethod method) {
  for (const auto& n : kMethodNames)
    if (n.method == method) return n.nick;
  return "unknown";
}

const char* thesis_name(CalibrationMethod method) {
  for (const auto& n : kMethodNames)
    if (n.method == method) return n.thesis;
  return "UNKNOWN";
}

CalibrationMethod parse_calibration_method(const std::string& name) {
  std::string valid;
  for (const auto& n : kMethodNames) {
    if (name == n.nick) return n.method;
    valid += valid.empty() ? "" : ", ";
    valid += n.nick;
  }
  throw std::invalid_argument("unknown calibration method \"" + name + "\" (valid: " + valid + ")");
}

cv::Matx22d PlaneModel::jacobian(cv::Point2d px) const {
  const double h = 0.5;
  const cv::Point2d dx = (to_mm(px + cv::Point2d(h, 0)) - to_mm(px - cv::Point2d(h, 0))) / (2 * h);
  const cv::Point2d dy = (to_mm(px + cv::Point2d(0, h)) - to_mm(px - cv::Point2d(0, h))) / (2 * h);
  return cv::Matx22d(dx.x, dy.x, dx.y, dy.y);
}

Calibration Calibration::uniform(double pixels_per_mm, cv::Size image_size) {
  if (!std::isfinite(pixels_per_mm) || pixels_per_mm <= 0)
    throw std::invalid_argument("pixels_per_mm must be finite and > 0 (got " + std::to_string(pixels_per_mm) + ")");
  return Calibration(std::make_shared<UniformScale>(pixels_per_mm), image_size, true);
}

Calibration::Calibration(std::shared_ptr<const PlaneModel> model, cv::Size image_size)
    : Calibration(std::move(model), image_size, false) {}

Calibration::Calibration(std::shared_ptr<const PlaneModel> model, cv::Size image_size, bool any_size)
    : model_(std::move(model)), image_size_(image_size) {
  if (!model_) throw std::invalid_argument("Calibration: no model");
  if (!any_size && (image_size.width <= 0 || image_size.height <= 0))
    throw std::invalid_argument("Calibration: image size must be positive");
}

void Calibration::to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const {
  mm.resize(px.size());
  for (size_t i = 0; i < px.size(); ++i) mm[i] = model_->to_mm(px[i]);
}

double Calibration::pixel_area_mm2(cv::Point2d px) const { return std::abs(cv::determinant(jacobian(px))); }

double Calibration::pixels_per_mm_at(cv::Point2d px) const { return 1.0 / std::sqrt(pixel_area_mm2(px)); }

}  // namespace rice
