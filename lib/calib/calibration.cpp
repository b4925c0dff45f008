#include "calibration.h"

#include <cmath>

namespace rice {

namespace {

class UniformScale final : public PlaneModel {
 public:
  explicit UniformScale(double pixels_per_mm) : mm_per_px_(1.0 / pixels_per_mm) {}
  CalibrationMethod method() const override { return CalibrationMethod::uniform; }
  cv::Point2d to_mm(cv::Point2d px) const override { return px * mm_per_px_; }
  // One multiply per coordinate in a loop that vectorises (no call per point).
  void points_to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const override {
    mm.resize(px.size());
    const double scale = mm_per_px_;
    const double* in = &px.data()->x;
    double* out = &mm.data()->x;
    for (size_t i = 0; i < 2 * px.size(); ++i) out[i] = in[i] * scale;
  }
  cv::Matx22d jacobian(cv::Point2d) const override { return cv::Matx22d(mm_per_px_, 0, 0, mm_per_px_); }

 private:
  double mm_per_px_;
};

// A model seen through a resampling of the frame: new px = old px * scale.
class ScaledFrame final : public PlaneModel {
 public:
  ScaledFrame(std::shared_ptr<const PlaneModel> base, double sx, double sy) : base_(std::move(base)), sx_(sx), sy_(sy) {}
  CalibrationMethod method() const override { return base_->method(); }
  cv::Point2d to_mm(cv::Point2d px) const override { return base_->to_mm(cv::Point2d(px.x / sx_, px.y / sy_)); }
  cv::Matx22d jacobian(cv::Point2d px) const override {
    const cv::Matx22d j = base_->jacobian(cv::Point2d(px.x / sx_, px.y / sy_));
    return cv::Matx22d(j(0, 0) / sx_, j(0, 1) / sy_, j(1, 0) / sx_, j(1, 1) / sy_);
  }

 private:
  std::shared_ptr<const PlaneModel> base_;
  double sx_, sy_;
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

void PlaneModel::points_to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const {
  mm.resize(px.size());
  for (size_t i = 0; i < px.size(); ++i) mm[i] = to_mm(px[i]);
}

void Calibration::to_mm(const std::vector<cv::Point2d>& px, std::vector<cv::Point2d>& mm) const {
  model_->points_to_mm(px, mm);
}

Calibration Calibration::scaled(double sx, double sy) const {
  if (!std::isfinite(sx) || !std::isfinite(sy) || sx <= 0 || sy <= 0)
    throw std::invalid_argument("Calibration::scaled: scale factors must be finite and > 0");
  if (sx == 1.0 && sy == 1.0) return *this;
  cv::Size size = image_size_;
  if (!size.empty()) size = cv::Size((int)std::lround(size.width * sx), (int)std::lround(size.height * sy));
  return Calibration(std::make_shared<ScaledFrame>(model_, sx, sy), size, size.empty());
}

double Calibration::pixel_area_mm2(cv::Point2d px) const { return std::abs(cv::determinant(jacobian(px))); }

double Calibration::pixels_per_mm_at(cv::Point2d px) const { return 1.0 / std::sqrt(pixel_area_mm2(px)); }

}  // namespace rice
