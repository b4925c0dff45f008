// Each segmentation method (rice::segment_frame) on 1360x1024 simulator
// frames, against the OpenCV floor of one global Otsu threshold, measured in
// the same run. Medians over repetitions; the target for the default
// (SMOOTHHYBRIDHIST) is under 2 ms per frame on one core (`make bench` pins
// one core).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "segment/segmenter.h"
#include "sim/chute_sim.h"

namespace {

const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> f = [] {
    rice::sim::SimParams p;  // 1360x1024, the simulator's defaults
    rice::sim::ChuteSimulator sim(p, 2024);
    std::vector<cv::Mat> out;
    for (int i = 0; i < 8; ++i) out.push_back(sim.next_frame().image);
    return out;
  }();
  return f;
}

void BM_Floor_OpenCvOtsu(benchmark::State& state) {
  cv::Mat binary;
  size_t i = 0;
  for (auto _ : state) {
    cv::threshold(frames()[i++ % frames().size()], binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    benchmark::DoNotOptimize(binary.data);
  }
}

void BM_Segment(benchmark::State& state) {
  rice::SegmentParams params;
  params.method = static_cast<rice::SegmentMethod>(state.range(0));
  state.SetLabel(rice::thesis_name(params.method));
  cv::Mat binary;
  size_t i = 0;
  for (auto _ : state) {
    rice::segment_frame(frames()[i++ % frames().size()], params, binary);
    benchmark::DoNotOptimize(binary.data);
  }
}

}  // namespace

BENCHMARK(BM_Floor_OpenCvOtsu)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Segment)
    ->DenseRange(0, 8)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
