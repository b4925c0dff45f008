// Per-stage cost of the measuring chain on 1360x1024 frames with about 60
// kernels, against an OpenCV floor (global Otsu + findContours) measured in
// the same run. Prints the medians and the chain/floor ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "length/kernel_measure.h"
#include "segment/post_filters.h"
#include "segment/smooth_hybrid_hist.h"
#include "sim/chute_sim.h"
#include "singles/lwc.h"
#include "library_chain.h"

namespace {

const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> f = [] {
    rice::sim::SimParams p;
    p.coverage = 0.06;  // about 60 kernels per 1360x1024 frame
    rice::sim::ChuteSimulator sim(p, 2024);
    std::vector<cv::Mat> out;
    for (int i = 0; i < 16; ++i) out.push_back(sim.next_frame().image);
    return out;
  }();
  return f;
}

struct Segmented {
  cv::Mat binary;
  std::vector<rice::SegmentedObject> objects;
};

const std::vector<Segmented>& segmented() {
  static const std::vector<Segmented> s = [] {
    std::vector<Segmented> out;
    for (const cv::Mat& f : frames()) {
      Segmented x;
      rice::segment_smooth_hybrid_hist(f, rice::SmoothHybridHistParams{}, x.binary);
      x.objects = rice::extract_objects(x.binary, rice::PostFilterParams{});
      out.push_back(std::move(x));
    }
    return out;
  }();
  return s;
}

void BM_Floor_GlobalOtsuFindContours(benchmark::State& state) {
  cv::Mat binary;
  std::vector<std::vector<cv::Point>> contours;
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& f = frames()[i++ % frames().size()];
    cv::threshold(f, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
}

void BM_Stage_SmoothHybridHist(benchmark::State& state) {
  cv::Mat binary;
  size_t i = 0;
  for (auto _ : state) {
    rice::segment_smooth_hybrid_hist(frames()[i++ % frames().size()], rice::SmoothHybridHistParams{}, binary);
    benchmark::DoNotOptimize(binary.data);
  }
}

void BM_Stage_PostFilters(benchmark::State& state) {
  size_t i = 0;
  for (auto _ : state) {
    auto objects = rice::extract_objects(segmented()[i++ % segmented().size()].binary, rice::PostFilterParams{});
    benchmark::DoNotOptimize(objects.data());
  }
}

void BM_Stage_Singles(benchmark::State& state) {
  size_t i = 0;
  int singles = 0;
  for (auto _ : state) {
    for (const auto& o : segmented()[i++ % segmented().size()].objects)
      if (o.flag == rice::SegmentFlag::kept) singles += rice::detect_single(o.contour, rice::LwcParams{}, rice::kDefaultPixelsPerMm).single;
  }
  benchmark::DoNotOptimize(singles);
}

void BM_Stage_Length(benchmark::State& state) {
  size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    const size_t k = i++ % segmented().size();
    for (const auto& o : segmented()[k].objects)
      if (o.flag == rice::SegmentFlag::kept)
        sum += rice::measure_kernel(frames()[k % frames().size()], o.contour, o.area_px, rice::KernelMeasureParams{})
                   .length_mm;
  }
  benchmark::DoNotOptimize(sum);
}

// The sub-pixel boundary alone, on one frame (in cache) and on every frame in turn.
void BM_Stage_RefineOneFrame(benchmark::State& state) {
  size_t points = 0;
  for (auto _ : state) {
    for (const auto& o : segmented()[0].objects)
      if (o.flag == rice::SegmentFlag::kept) points += rice::refine_boundary_to_edge(frames()[0], o.contour).size();
  }
  benchmark::DoNotOptimize(points);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Stage_Refine(benchmark::State& state) {
  size_t i = 0, points = 0;
  for (auto _ : state) {
    const size_t k = i++ % segmented().size();
    for (const auto& o : segmented()[k].objects)
      if (o.flag == rice::SegmentFlag::kept) points += rice::refine_boundary_to_edge(frames()[k], o.contour).size();
  }
  benchmark::DoNotOptimize(points);
}

// Everything the elements run per frame with their defaults, in the library (library_chain.h).
void BM_Chain(benchmark::State& state) {
  rice_bench::LibraryChain chain;
  size_t i = 0;
  int singles = 0;
  for (auto _ : state) {
    const size_t k = i++;  // one frame every 50 ms
    singles += chain.process(frames()[k % frames().size()], static_cast<int64_t>(k + 1) * 50000000);
  }
  benchmark::DoNotOptimize(singles);
}

// Records the median of each benchmark for the summary.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median_real_ms, median_cpu_ms;  // the benchmarks report in ms
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        median_real_ms[r.run_name.function_name] = r.GetAdjustedRealTime();
        median_cpu_ms[r.run_name.function_name] = r.GetAdjustedCPUTime();
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

// The minimum beside the median: on a shared machine the least disturbed repetition.
double minimum_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
#define RICE_BENCH(fn)                                                                                  \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true)->ComputeStatistics( \
      "min", minimum_of)
RICE_BENCH(BM_Floor_GlobalOtsuFindContours);
RICE_BENCH(BM_Stage_SmoothHybridHist);
RICE_BENCH(BM_Stage_PostFilters);
RICE_BENCH(BM_Stage_Singles);
RICE_BENCH(BM_Stage_Length);
RICE_BENCH(BM_Stage_RefineOneFrame);
RICE_BENCH(BM_Stage_Refine);
RICE_BENCH(BM_Chain);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  size_t kernels = 0;
  for (const auto& s : segmented()) kernels += s.objects.size();
  std::printf("frames: 1360x1024, %.1f objects per frame on average\n",
              static_cast<double>(kernels) / static_cast<double>(segmented().size()));
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // CPU time is the figure to compare on a shared machine; wall time is shown beside it.
  const auto& cpu = reporter.median_cpu_ms;
  const auto& real = reporter.median_real_ms;
  if (cpu.count("BM_Floor_GlobalOtsuFindContours") && cpu.count("BM_Chain")) {
    std::printf("\nmedian per frame (CPU time; wall time in brackets):\n");
    for (const auto& [name, ms] : cpu) std::printf("  %-34s %7.3f ms  (%7.3f ms)\n", name.c_str(), ms, real.at(name));
    const double chain = cpu.at("BM_Chain"), floor = cpu.at("BM_Floor_GlobalOtsuFindContours");
    std::printf("chain / floor ratio: %.2f (aim: 3 or less)\n", chain / floor);
    std::printf("chain frames per second on one core: %.0f (aim: at least 400)\n", 1000.0 / chain);
  }
  benchmark::Shutdown();
  return 0;
}
