// Each segmentation method (rice::segment_frame) on 1360x1024 simulator
// frames, against the OpenCV floor of one global Otsu threshold, measured in
// the same run. Medians over repetitions; the target for the default
// (SMOOTHHYBRIDHIST) is under 2 ms per frame on one core (`make bench` pins
// one core). Also the default's two steps apart, and 16-bit (Mono12) frames:
// the binning of grey_binning.h and the default on them.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "segment/grey_binning.h"
#include "segment/segmenter.h"
#include "segment/smooth_hybrid_hist.h"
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

// The same frames from a Mono12 camera (0..4095 in 16 bits), as
// rice-fake-camera --pixel-format mono16 --significant-bits 12 serves them.
const std::vector<cv::Mat>& frames_mono12() {
  static const std::vector<cv::Mat> f = [] {
    std::vector<cv::Mat> out;
    for (const cv::Mat& g : frames()) {
      cv::Mat m;
      g.convertTo(m, CV_16U, 4095.0 / 255.0);
      out.push_back(m);
    }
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

// The default's two steps apart: tile thresholds (histograms, Otsu, the
// Gaussian) and their per-pixel interpolation and compare.
void BM_ComputeTileThresholds(benchmark::State& state) {
  size_t i = 0;
  for (auto _ : state) {
    const rice::TileThresholds t =
        rice::compute_tile_thresholds(frames()[i++ % frames().size()], rice::SmoothHybridHistParams{});
    benchmark::DoNotOptimize(t.smoothed.data);
  }
}

void BM_ApplyTileThresholds(benchmark::State& state) {
  std::vector<rice::TileThresholds> thresholds;
  for (const cv::Mat& f : frames())
    thresholds.push_back(rice::compute_tile_thresholds(f, rice::SmoothHybridHistParams{}));
  cv::Mat binary;
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % frames().size();
    rice::apply_tile_thresholds(frames()[k], thresholds[k], binary);
    benchmark::DoNotOptimize(binary.data);
  }
}

// 16-bit frames (grey_binning.h): the binning's share, then the whole method.
void BM_Grey16Binning(benchmark::State& state) {
  cv::Mat binned;
  size_t i = 0;
  for (auto _ : state) {
    const cv::Mat& f = frames_mono12()[i++ % frames_mono12().size()];
    rice::bin_grey16(f, rice::occupied_range_binning(f), binned);
    benchmark::DoNotOptimize(binned.data);
  }
}

void BM_Segment16(benchmark::State& state) {
  rice::SegmentParams params;
  params.method = static_cast<rice::SegmentMethod>(state.range(0));
  state.SetLabel(std::string(rice::thesis_name(params.method)) + " Mono12");
  cv::Mat binary;
  size_t i = 0;
  for (auto _ : state) {
    rice::segment_frame(frames_mono12()[i++ % frames_mono12().size()], params, binary);
    benchmark::DoNotOptimize(binary.data);
  }
}

}  // namespace

BENCHMARK(BM_ComputeTileThresholds)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ApplyTileThresholds)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Grey16Binning)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Segment16)
    ->Arg(static_cast<int>(rice::SegmentMethod::smoothhybridhist))
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Floor_OpenCvOtsu)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Segment)
    ->DenseRange(0, 8)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
