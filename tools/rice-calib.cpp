// rice-calib: fits a camera calibration (§3.1) from an image of the dot-grid
// target, writes the calibration file, and prints its figures of merit in the
// form of Tables 3.1/3.2, optionally measured on other target images
// (--check) and with the diagnostic plots of Appendix A (--plots).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "calib/calibration_file.h"
#include "calib/calibration_fit.h"
#include "common/cli.h"

namespace {

struct Evaluated {
  std::string image;
  rice::TargetDetection detection;
};

void print_row(const char* direction, const std::string& method, const rice::DirectionMerit& m) {
  std::printf("%-10s  %-12s  %9.3f  %14.1f  %12.1f  %6d\n", direction, method.c_str(), m.mean_mm, m.eps_sigma_um,
              m.eps_mu_um, m.pairs);
}

rice::DirectionMerit average(const std::vector<rice::DirectionMerit>& v) {
  rice::DirectionMerit a;
  for (const auto& m : v) {
    a.pairs += m.pairs;
    a.mean_mm += m.mean_mm / v.size();
    a.eps_sigma_um += m.eps_sigma_um / v.size();
    a.eps_mu_um += m.eps_mu_um / v.size();
    a.true_mm = m.true_mm;
  }
  return a;
}

// A plain line/bar chart into a PNG: axes, tick labels, title.
class Chart {
 public:
  Chart(const std::string& title, const std::string& x_label, const std::string& y_label, double x0, double x1,
        double y0, double y1)
      : image_(480, 640, CV_8UC3, cv::Scalar(255, 255, 255)),
        x0_(x0),
        x1_(x1 > x0 ? x1 : x0 + 1),
        y0_(y0),
        y1_(y1 > y0 ? y1 : y0 + 1) {
    cv::putText(image_, title, {70, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    cv::putText(image_, "x: " + x_label, {70, 470}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::putText(image_, "y: " + y_label, {400, 470}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::rectangle(image_, {kLeft, kTop}, {kRight, kBottom}, {0, 0, 0});
    for (int i = 0; i <= 4; ++i) {
      char b[32];
      const double xv = x0_ + (x1_ - x0_) * i / 4, yv = y0_ + (y1_ - y0_) * i / 4;
      std::snprintf(b, sizeof b, "%.4g", xv);
      cv::putText(image_, b, {px(xv) - 15, kBottom + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
      std::snprintf(b, sizeof b, "%.5g", yv);
      cv::putText(image_, b, {5, py(yv) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
      cv::line(image_, {kLeft - 4, py(yv)}, {kLeft, py(yv)}, {0, 0, 0});
    }
  }
  void bar(double xa, double xb, double y) {
    cv::rectangle(image_, {px(xa), py(y)}, {px(xb), py(y0_)}, {180, 120, 60}, cv::FILLED);
  }
  void polyline(const std::vector<cv::Point2d>& points, cv::Scalar colour) {
    for (size_t i = 0; i + 1 < points.size(); ++i)
      cv::line(image_, {px(points[i].x), py(points[i].y)}, {px(points[i + 1].x), py(points[i + 1].y)}, colour, 2,
               cv::LINE_AA);
    for (const auto& p : points) cv::circle(image_, {px(p.x), py(p.y)}, 3, colour, cv::FILLED, cv::LINE_AA);
  }
  void hline(double y, cv::Scalar colour) { cv::line(image_, {kLeft, py(y)}, {kRight, py(y)}, colour, 1); }
  bool write(const std::string& path) const { return cv::imwrite(path, image_); }

 private:
  static constexpr int kLeft = 70, kRight = 620, kTop = 40, kBottom = 440;
  int px(double x) const { return kLeft + static_cast<int>(std::lround((x - x0_) / (x1_ - x0_) * (kRight - kLeft))); }
  int py(double y) const {
    return kBottom - static_cast<int>(std::lround((std::clamp(y, y0_, y1_) - y0_) / (y1_ - y0_) * (kBottom - kTop)));
  }
  cv::Mat image_;
  double x0_, x1_, y0_, y1_;
};

// Appendix A: histogram of the pair distances; mean distance of the horizontal
// pairs per column and of the vertical pairs per row (normalised by the true
// distance).
bool write_plots(const std::string& dir, const std::string& method, const std::vector<rice::PairMeasure>& pairs,
                 double pair_mm) {
  std::vector<double> d;
  std::map<int, std::pair<double, int>> per_column, per_row;
  for (const auto& p : pairs) {
    if (p.direction == rice::PairDirection::diagonal) continue;
    d.push_back(p.measured_mm);
    auto& slot = p.direction == rice::PairDirection::horizontal ? per_column[p.first.x] : per_row[p.first.y];
    slot.first += p.measured_mm / p.true_mm;
    ++slot.second;
  }
  if (d.empty()) return true;
  double lo = *std::min_element(d.begin(), d.end()), hi = *std::max_element(d.begin(), d.end());
  const double half = std::max({std::abs(lo - pair_mm), std::abs(hi - pair_mm), 0.01});
  lo = pair_mm - half, hi = pair_mm + half;
  constexpr int kBins = 40;
  std::vector<int> counts(kBins, 0);
  for (double v : d) ++counts[std::min(kBins - 1, static_cast<int>((v - lo) / (hi - lo) * kBins))];
  Chart h(method + ": histogram of distances between pairs of control points", "distance (mm)", "pairs", lo, hi, 0,
          *std::max_element(counts.begin(), counts.end()) * 1.1);
  for (int b = 0; b < kBins; ++b) h.bar(lo + (hi - lo) * b / kBins, lo + (hi - lo) * (b + 1) / kBins, counts[b]);
  bool ok = h.write(dir + "/" + method + "_histogram.png");
  for (int axis = 0; axis < 2; ++axis) {
    const auto& m = axis == 0 ? per_column : per_row;
    if (m.empty()) continue;
    std::vector<cv::Point2d> points;
    double y_lo = 1, y_hi = 1;
    for (const auto& [k, v] : m) {
      points.emplace_back(k, v.first / v.second);
      y_lo = std::min(y_lo, points.back().y), y_hi = std::max(y_hi, points.back().y);
    }
    const double pad = std::max(1e-4, 0.1 * (y_hi - y_lo));
    Chart c(method + (axis == 0 ? ": normalised mean distance, horizontal pairs per column"
                                : ": normalised mean distance, vertical pairs per row"),
            axis == 0 ? "lattice column" : "lattice row", "distance / true", points.front().x, points.back().x,
            y_lo - pad, y_hi + pad);
    c.hline(1.0, {0, 160, 0});
    c.polyline(points, {40, 40, 200});
    ok = c.write(dir + "/" + method + (axis == 0 ? "_columns.png" : "_rows.png")) && ok;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::string method_name = "prm", output = "calibration.yaml", plots, write_method = "prm";
  std::vector<std::string> checks;
  double pitch_mm = 2.0, dot_mm = 1.0, uncalibrated_ppm = 12.0, pair_mm = 12.0, slse_sigma = 2.0, bdm_focal = 0.0;
  long long dust_px = 65, prm_degree = 3, slse_kernel = 7;
  bool snap = false, no_write = false;
  rice_cli::Options options("rice-calib [OPTION...] TARGET_IMAGE",
                            "Fits a camera calibration (thesis §3.1) from one image (PNG, 8 or "
                            "16-bit) of the dot-grid target\n"
                            "(§3.1.1: dots of --dot-diameter-mm at --pitch-mm), writes the "
                            "calibration file (--output) and prints\n"
                            "the figures of merit of Tables 3.1/3.2: the mean, eps_sigma (standard "
                            "deviation) and eps_mu (|mean -\n"
                            "true|) of the distances between control points --pair-distance-mm "
                            "apart, along the rows, the columns,\n"
                            "both (90 deg) and diagonally (45 deg, true distance 12 sqrt 2 mm), "
                            "uncalibrated and calibrated.\n"
                            "With --check the figures are measured on those target images instead "
                            "(another rotation and position\n"
                            "than the fitted one is the honest test), averaged when several. Exit "
                            "status 1 when no target is found.");
  options.text("method", "NAME", &method_name, "prm, slse, lse, bdm, uniform, or all (every method)")
      .text("output", "FILE", &output, "calibration file to write (YAML, lib/calib/calibration_file.h)")
      .text("write-method", "NAME", &write_method, "with --method all: the method whose calibration is written")
      .flag("no-write", &no_write, "do not write a calibration file")
      .texts("check", "IMAGE", &checks, "evaluate on this target image (repeatable)")
      .text("plots", "DIR", &plots,
            "write the Appendix A diagnostic plots (PNG) for each method into "
            "DIR")
      .real("pitch-mm", "MM", &pitch_mm, "target dot pitch (§3.1.1)")
      .real("dot-diameter-mm", "MM", &dot_mm, "target dot diameter (§3.1.1)")
      .integer("dust-area-px", "PX", &dust_px, "blobs smaller than this are dust (§3.1.1)")
      .real("pixels-per-mm", "V", &uncalibrated_ppm,
            "scale of the UNCALIBRATED rows (Table 3.1: 12); 0 = estimated "
            "from the target (§3.1.5)")
      .real("pair-distance-mm", "MM", &pair_mm, "distance between the control points of a pair (Experiment 3.1)")
      .integer("prm-degree", "N", &prm_degree, "PRM polynomial degree (§3.1.4)")
      .integer("slse-kernel", "N", &slse_kernel, "SLSE Gaussian kernel size, odd (§3.1.3)")
      .real("slse-sigma", "V", &slse_sigma, "SLSE Gaussian sigma in lattice steps (§3.1.3)")
      .flag("lattice-snap", &snap, "LSE/SLSE: map by the nearest control point only (§3.1.2 literally)")
      .real("bdm-focal-px", "PX", &bdm_focal, "BDM fixed focal length in pixels (0 = the larger image side)");
  std::vector<std::string> positionals;
  bool stop = false;
  if (const int rc = options.parse(argc, argv, 1, &positionals, &stop); rc != 0 || stop) return rc;
  if (positionals.size() != 1) return options.error("one TARGET_IMAGE is needed");

  std::vector<rice::CalibrationMethod> methods;
  try {
    if (method_name == "all")
      methods = {rice::CalibrationMethod::bdm, rice::CalibrationMethod::lse, rice::CalibrationMethod::slse,
                 rice::CalibrationMethod::prm};
    else
      methods = {rice::parse_calibration_method(method_name)};
    rice::parse_calibration_method(write_method);
  } catch (const std::invalid_argument& e) {
    return options.error(e.what());
  }
  rice::TargetParams target;
  target.pitch_mm = pitch_mm;
  target.dot_diameter_mm = dot_mm;
  target.dust_area_px = static_cast<int>(dust_px);
  rice::CalibrationFitParams fit;
  fit.prm_degree = static_cast<int>(prm_degree);
  fit.slse_kernel_size = static_cast<int>(slse_kernel);
  fit.slse_sigma = slse_sigma;
  fit.lattice_interpolate = !snap;
  fit.bdm.focal_px = bdm_focal;
  fit.uncalibrated_pixels_per_mm = uncalibrated_ppm;
  fit.pair_distance_mm = pair_mm;

  auto load = [](const std::string& path, cv::Mat& image) {
    image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
    if (image.empty()) {
      std::fprintf(stderr, "rice-calib: cannot read '%s' as an image\n", path.c_str());
      return false;
    }
    return true;
  };
  cv::Mat image;
  if (!load(positionals[0], image)) return 1;
  rice::TargetDetection detection;
  try {
    detection = rice::detect_target(image, target);
  } catch (const rice::TargetNotFound& e) {
    std::fprintf(stderr, "rice-calib: %s: %s\nNo calibration file written.\n", positionals[0].c_str(), e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    return options.error(e.what());
  }
  std::printf("Fitted on %s: %s\n", positionals[0].c_str(), detection.summary().c_str());

  std::vector<Evaluated> evaluated;
  for (const auto& path : checks) {
    cv::Mat other;
    if (!load(path, other)) return 1;
    if (other.size() != image.size()) {
      std::fprintf(stderr, "rice-calib: '%s' is %dx%d, the fitted image %dx%d\n", path.c_str(), other.cols, other.rows,
                   image.cols, image.rows);
      return 1;
    }
    try {
      evaluated.push_back({path, rice::detect_target(other, target)});
    } catch (const rice::TargetNotFound& e) {
      std::fprintf(stderr, "rice-calib: %s: %s\n", path.c_str(), e.what());
      return 1;
    }
    std::printf("Checked on %s: %s\n", path.c_str(), evaluated.back().detection.summary().c_str());
  }
  const bool on_fitted = evaluated.empty();
  if (on_fitted) evaluated.push_back({positionals[0], detection});

  std::vector<std::pair<std::string, rice::Calibration>> calibrations;
  try {
    calibrations.emplace_back("UNCALIBRATED", rice::uncalibrated(detection, fit));
    for (auto m : methods) {
      if (m == rice::CalibrationMethod::uniform) continue;
      fit.method = m;
      calibrations.emplace_back(rice::thesis_name(m), rice::fit_calibration(detection, image.size(), fit));
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rice-calib: %s\n", e.what());
    return 1;
  }

  std::printf("\nPairs of control points %.3g mm apart, measured on %s%s\n", pair_mm,
              on_fitted ? "the fitted image (optimistic: the same control points)" : "the --check image(s)",
              evaluated.size() > 1 ? ", averaged over the images" : "");
  std::printf("%-10s  %-12s  %9s  %14s  %12s  %6s\n", "Direction", "Method", "Mean (mm)", "eps_sigma (um)",
              "eps_mu (um)", "pairs");
  const char* names[] = {"90 deg", "45 deg", "rows", "columns"};
  for (int dir = 0; dir < 4; ++dir) {
    for (const auto& [name, calibration] : calibrations) {
      std::vector<rice::DirectionMerit> per_image;
      for (const auto& e : evaluated) {
        // The UNCALIBRATED scale is that of each evaluated image (psi of §3.1.5
        // when --pixels-per-mm 0).
        const rice::Calibration& c = name == "UNCALIBRATED" ? rice::uncalibrated(e.detection, fit) : calibration;
        const rice::FiguresOfMerit f = rice::evaluate_calibration(e.detection, c, pair_mm);
        per_image.push_back(dir == 0 ? f.orthogonal : dir == 1 ? f.diagonal : dir == 2 ? f.horizontal : f.vertical);
      }
      print_row(names[dir], name, average(per_image));
    }
  }

  if (!plots.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(plots, ec);
    for (const auto& [name, calibration] : calibrations) {
      std::string file = name;
      for (char& ch : file) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      const rice::Calibration& c =
          name == "UNCALIBRATED" ? rice::uncalibrated(evaluated[0].detection, fit) : calibration;
      if (!write_plots(plots, file, rice::measure_pairs(evaluated[0].detection, c, pair_mm), pair_mm)) {
        std::fprintf(stderr, "rice-calib: cannot write plots into '%s'\n", plots.c_str());
        return 1;
      }
    }
    std::printf("\nAppendix A plots (of %s) in %s\n", evaluated[0].image.c_str(), plots.c_str());
  }

  if (!no_write) {
    const rice::CalibrationMethod chosen =
        methods.size() == 1 ? methods[0] : rice::parse_calibration_method(write_method);
    for (const auto& [name, calibration] : calibrations) {
      if (name != rice::thesis_name(chosen)) continue;
      try {
        const rice::FiguresOfMerit f = rice::evaluate_calibration(evaluated[0].detection, calibration, pair_mm);
        rice::write_calibration_file(output, calibration, &f);
      } catch (const rice::CalibrationFileError& e) {
        std::fprintf(stderr, "rice-calib: %s\n", e.what());
        return 1;
      }
      std::printf("\nWrote the %s calibration to %s\n", name.c_str(), output.c_str());
    }
  }
  return 0;
}
