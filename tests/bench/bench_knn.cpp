// Shape classification cost per kernel (issue: under 20 us per kernel per
// feature on one core) with a 6,000-vector model per feature, the size of the
// thesis's Exp. 5.5 training set (3,000 broken + 3,000 head, 16 elements per
// feature). Baseline in the same run: the brute-force distance scan alone
// (cv::batchDistance over the same 6,000 x 16 floats), which every estimator
// needs. Prints the medians and, at the end, each estimator's ratio to it.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/shape_model.h"
#include "knn/knn_feature_model.h"
#include "shape/shape_features.h"

namespace {

constexpr int kVectors = 6000;
constexpr int kDim = 16;

// Two overlapping Gaussian classes of 3,000 16-element vectors each.
rice::LabelledVectors training_set(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  rice::LabelledVectors s;
  for (int i = 0; i < kVectors; ++i) {
    std::vector<double> v(kDim);
    for (double& x : v) x = n(rng) + (i % 2 ? 0.8 : 0.0);
    s.add(v, i % 2);
  }
  return s;
}

const rice::KnnFeatureModel& model() {
  static const rice::KnnFeatureModel m(training_set(1), rice::KnnModelParams{});
  return m;
}

const std::vector<std::vector<float>>& queries() {
  static const std::vector<std::vector<float>> q = [] {
    const rice::LabelledVectors s = training_set(2);
    std::vector<std::vector<float>> out;
    for (size_t i = 0; i < 256; ++i) out.emplace_back(s.row(i), s.row(i) + kDim);
    return out;
  }();
  return q;
}

std::map<std::string, double>& medians() {
  static std::map<std::string, double> m;
  return m;
}

void BM_Baseline_BatchDistance(benchmark::State& state) {
  const rice::LabelledVectors& t = model().training();
  const cv::Mat train(kVectors, kDim, CV_32F, const_cast<float*>(t.values.data()));
  cv::Mat dist;
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat q(1, kDim, CV_32F, const_cast<float*>(queries()[i++ % queries().size()].data()));
    cv::batchDistance(q, train, dist, CV_32F, cv::noArray(), cv::NORM_L2SQR, 0);
    benchmark::DoNotOptimize(dist.data);
  }
}

void BM_Estimator(benchmark::State& state) {
  const rice::KnnEstimator e = rice::all_knn_estimators()[static_cast<size_t>(state.range(0))];
  state.SetLabel(rice::to_string(e));
  size_t i = 0;
  for (auto _ : state) {
    const rice::Posterior p = model().posterior(queries()[i++ % queries().size()].data(), e);
    benchmark::DoNotOptimize(p.data());
  }
}

// Features of one kernel outline (a cut ellipse of 300 contour points, the
// size of a kernel's pixel contour at 12 px/mm).
void BM_ShapeFeature(benchmark::State& state) {
  const rice::ShapeFeature f = static_cast<rice::ShapeFeature>(state.range(0));
  state.SetLabel(rice::to_string(f));
  std::vector<cv::Point2d> outline;
  for (int i = 0; i < 300; ++i) {
    const double t = 2 * CV_PI * i / 300;
    outline.emplace_back(std::min(3.3 * std::cos(t), 2.0), std::sin(t));
  }
  for (auto _ : state) {
    const std::vector<double> v = rice::compute_shape_feature(outline, {f, kDim});
    benchmark::DoNotOptimize(v.data());
  }
}

BENCHMARK(BM_Baseline_BatchDistance)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Estimator)->DenseRange(0, 9)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ShapeFeature)->DenseRange(0, 2)->Repetitions(5)->ReportAggregatesOnly(true);

// Collects the medians to print the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.aggregate_name == "median")
        medians()[r.run_name.str() + (r.report_label.empty() ? "" : " " + r.report_label)] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double baseline = 0.0;
  for (const auto& [name, t] : medians())
    if (name.rfind("BM_Baseline", 0) == 0) baseline = t;
  std::printf("\nMedian CPU time per kernel per feature (6,000 x 16 model, K = 3) and ratio to the distance scan:\n");
  for (const auto& [name, t] : medians())
    std::printf("  %-60s %9.2f us  %5.2fx\n", name.c_str(), t / 1000.0, baseline > 0 ? t / baseline : 0.0);
  return 0;
}
