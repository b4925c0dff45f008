// rice-plot: turns a batch report (JSON Lines from ricebatch) into PNG plots:
// broken % per batch with its 95 % interval (thesis Fig. 6.3, 6.5), and the
// length histogram with tau marked (Fig. 4.3).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/cli.h"
#include "eval/json_line_reader.h"

namespace {

// A white canvas with a framed plotting area and linear axes.
class Chart {
 public:
  Chart(int width, int height, double x0, double x1, double y0, double y1)
      : img_(height, width, CV_8UC3, cv::Scalar(255, 255, 255)), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {
    area_ = cv::Rect(80, 56, width - 110, height - 116);
    if (!(x1_ > x0_)) x1_ = x0_ + 1;
    if (!(y1_ > y0_)) y1_ = y0_ + 1;
  }
  cv::Point at(double x, double y) const {
    return {area_.x + static_cast<int>(std::lround((x - x0_) / (x1_ - x0_) * area_.width)),
            area_.y + area_.height - static_cast<int>(std::lround((y - y0_) / (y1_ - y0_) * area_.height))};
  }
  void axes(const std::string& title, const std::string& xlabel, const std::string& ylabel) {
    cv::rectangle(img_, area_, cv::Scalar(0, 0, 0), 1);
    text(title, {area_.x, 22}, 0.6);
    text(xlabel, {area_.x + area_.width / 2 - 60, area_.y + area_.height + 45}, 0.5);
    text(ylabel, {8, area_.y - 8}, 0.5);
    const double ystep = nice_step(y1_ - y0_), xstep = nice_step(x1_ - x0_);
    for (double y = std::ceil(y0_ / ystep) * ystep; y <= y1_ + 1e-9; y += ystep) {
      const cv::Point py = at(x0_, y);
      cv::line(img_, py, py + cv::Point(-5, 0), cv::Scalar(0, 0, 0));
      text(number(y), py + cv::Point(-70, 5), 0.45);
    }
    for (double x = std::ceil(x0_ / xstep) * xstep; x <= x1_ + 1e-9; x += xstep) {
      const cv::Point px = at(x, y0_);
      cv::line(img_, px, px + cv::Point(0, 5), cv::Scalar(0, 0, 0));
      text(number(x), px + cv::Point(-15, 22), 0.45);
    }
  }
  void line(double xa, double ya, double xb, double yb, cv::Scalar colour, int thickness = 1) {
    cv::line(img_, at(xa, ya), at(xb, yb), colour, thickness, cv::LINE_AA);
  }
  void dot(double x, double y, cv::Scalar colour) { cv::circle(img_, at(x, y), 4, colour, cv::FILLED, cv::LINE_AA); }
  void bar(double xa, double xb, double y, cv::Scalar colour) {
    cv::rectangle(img_, at(xa, y), at(xb, y0_), colour, cv::FILLED);
  }
  void legend(int row, const std::string& label, cv::Scalar colour) {
    const cv::Point p(area_.x + area_.width - 230, area_.y + 20 + 20 * row);
    cv::line(img_, p, p + cv::Point(25, 0), colour, 2);
    text(label, p + cv::Point(32, 5), 0.45);
  }
  bool save(const std::string& path) const { return cv::imwrite(path, img_); }

 private:
  // 1, 2 or 5 times a power of ten, giving about five ticks over the range.
  static double nice_step(double range) {
    const double raw = range / 5.0, p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  }
  static std::string number(double v) {
    if (std::abs(v) < 1e-12) v = 0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
  }
  void text(const std::string& s, cv::Point p, double scale) {
    cv::putText(img_, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::Mat img_;
  cv::Rect area_;
  double x0_, x1_, y0_, y1_;
};

const cv::Scalar kMeasured(180, 90, 20), kCorrected(40, 140, 40), kTruth(30, 30, 200), kTau(30, 30, 200);

int plot_batches(const std::vector<rice::JsonObject>& batches, const std::string& path) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& b : batches)
    for (const char* k : {"broken_pct_count", "broken_pct_count_corrected", "truth_population_broken_pct_count"}) {
      const double v = rice::json_number(b, k), h = rice::json_number(b, "broken_pct_count_ci95");
      if (!std::isnan(v)) {
        lo = std::min(lo, v - (std::isnan(h) ? 0 : h));
        hi = std::max(hi, v + (std::isnan(h) ? 0 : h));
      }
    }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const double pad = std::max(0.5, 0.1 * (hi - lo));
  Chart c(900, 500, -0.5, static_cast<double>(batches.size()) - 0.5, std::max(0.0, lo - pad), hi + pad);
  c.axes("Broken % by count per batch, with its 95 % interval", "batch", "broken %");
  bool corrected = false, truth = false;
  for (size_t i = 0; i < batches.size(); ++i) {
    const double x = static_cast<double>(i), v = rice::json_number(batches[i], "broken_pct_count");
    const double h = rice::json_number(batches[i], "broken_pct_count_ci95");
    if (!std::isnan(v)) {
      if (!std::isnan(h)) c.line(x, v - h, x, v + h, kMeasured, 2);
      c.dot(x, v, kMeasured);
    }
    const auto bc = batches[i].find("bias_correction");
    if (bc != batches[i].end() && bc->second.string != "none") {
      const double cv_ = rice::json_number(batches[i], "broken_pct_count_corrected");
      if (!std::isnan(cv_)) c.dot(x + 0.15, cv_, kCorrected), corrected = true;
    }
    const double t = rice::json_number(batches[i], "truth_population_broken_pct_count");
    if (!std::isnan(t)) c.line(x - 0.4, t, x + 0.4, t, kTruth, 2), truth = true;
  }
  c.legend(0, "measured, 95 % interval", kMeasured);
  if (corrected) c.legend(1, "bias-corrected", kCorrected);
  if (truth) c.legend(2, "simulator truth (flow)", kTruth);
  return c.save(path) ? 0 : 1;
}

int plot_histogram(const std::vector<rice::JsonObject>& batches, const std::string& path) {
  std::vector<double> counts;
  double bin = NAN, tau = NAN;
  for (const auto& b : batches) {
    const auto it = b.find("length_histogram");
    if (it == b.end()) continue;
    const std::vector<double>& h = it->second.numbers;
    if (counts.size() < h.size()) counts.resize(h.size(), 0.0);
    for (size_t i = 0; i < h.size(); ++i) counts[i] += std::isnan(h[i]) ? 0 : h[i];
    bin = rice::json_number(b, "length_histogram_bin_mm");
    tau = rice::json_number(b, "threshold_mm");
  }
  if (counts.empty() || std::isnan(bin)) {
    std::fprintf(stderr, "rice-plot: the report has no length_histogram\n");
    return 1;
  }
  const double total = std::max(1.0, [&] { double s = 0; for (double v : counts) s += v; return s; }());
  double top = 0;
  for (double v : counts) top = std::max(top, v / total);
  Chart c(900, 500, 0.0, bin * static_cast<double>(counts.size()), 0.0, top * 1.1);
  c.axes("Length distribution of the measured kernels, all batches", "length (mm)", "share of kernels");
  for (size_t i = 0; i < counts.size(); ++i)
    c.bar(bin * static_cast<double>(i) + bin * 0.05, bin * static_cast<double>(i + 1) - bin * 0.05, counts[i] / total,
          kMeasured);
  if (!std::isnan(tau)) {
    c.line(tau, 0, tau, top * 1.1, kTau, 2);
    c.legend(0, "tau = " + std::to_string(tau).substr(0, 4) + " mm", kTau);
  }
  return c.save(path) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string batches_png = "batches.png", histogram_png = "lengths.png";
  rice_cli::Options cli("rice-plot [OPTION...] REPORT.jsonl",
                        "Turns a ricebatch report (one JSON line per batch) into two PNG plots: broken % by\n"
                        "count per batch with its 95 % interval, the bias-corrected figure and the simulator's\n"
                        "truth where the report has them; and the length histogram of all batches with tau.");
  cli.text("batches", "FILE.png", &batches_png, "plot of broken % per batch")
      .text("histogram", "FILE.png", &histogram_png, "plot of the length histogram");
  std::vector<std::string> files;
  bool stop = false;
  if (int rc = cli.parse(argc, argv, 1, &files, &stop); rc || stop) return rc;
  if (files.size() != 1) return cli.error("give exactly one report file");
  std::ifstream in(files[0]);
  if (!in) {
    std::fprintf(stderr, "rice-plot: cannot open '%s'\n", files[0].c_str());
    return 1;
  }
  std::vector<rice::JsonObject> batches;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      batches.push_back(rice::parse_json_line(line));
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "rice-plot: %s:%zu: %s\n", files[0].c_str(), number, e.what());
      return 1;
    }
  }
  if (batches.empty()) {
    std::fprintf(stderr, "rice-plot: '%s' holds no batch line\n", files[0].c_str());
    return 1;
  }
  if (plot_batches(batches, batches_png) != 0 || plot_histogram(batches, histogram_png) != 0) {
    std::fprintf(stderr, "rice-plot: cannot write the PNG files\n");
    return 1;
  }
  std::printf("rice-plot: %zu batches -> %s, %s\n", batches.size(), batches_png.c_str(), histogram_png.c_str());
  return 0;
}
