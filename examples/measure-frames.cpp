// The library alone, on cv::Mat frames, without GStreamer: what an appliance
// with its own camera code does. Frames come from the chute simulator here
// (so the truth is known); an appliance passes its camera's frames instead.
//
//   c++ -std=c++17 measure-frames.cpp $(pkg-config --cflags --libs rice) -o measure-frames
//   ./measure-frames [FRAMES]
//
// Prints the batch's broken % by count with its 95 % half-width, and the
// simulator's truth over the kernels it drew single and whole.
#include <classify/length_rule.h>
#include <length/kernel_measure.h>
#include <segment/post_filters.h>
#include <segment/segmenter.h>
#include <sim/chute_sim.h>
#include <singles/lwc.h>
#include <stats/batch_stats.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 100;
  if (frames <= 0) {
    std::fprintf(stderr, "usage: %s [FRAMES > 0]\n", argv[0]);
    return 2;
  }
  try {
    rice::sim::SimParams sim_params;
    sim_params.coverage = 0.03;
    rice::sim::ChuteSimulator sim(sim_params, 5);

    const rice::SegmentParams segment;     // SMOOTHHYBRIDHIST, thesis §3.3.1
    const rice::PostFilterParams filters;  // dust, clump, edge, §3.3.2
    const rice::LwcParams singles;         // Length-Width-Corner, §4.2
    rice::KernelMeasureParams measure;     // PARALLELPRINCIPALAXIS, §2.4
    measure.pixels_per_mm = sim_params.pixels_per_mm;
    const rice::LengthRuleParams rule;  // tau = 3/4 of 6.6 mm, §4.1
    rice::BatchParams batch_params;
    batch_params.batch_grains = 0;  // one batch over every frame
    rice::BatchAccumulator batch(batch_params);

    unsigned long long truth_singles = 0, truth_broken = 0;
    cv::Mat binary;
    for (int i = 0; i < frames; ++i) {
      const rice::sim::SimFrame f = sim.next_frame();
      const cv::Mat& grey = f.image;  // any CV_8UC1 view, with its own stride
      batch.begin_frame(static_cast<int64_t>(i) * 50000000, grey.cols, grey.rows);
      rice::segment_frame(grey, segment, binary);
      for (const rice::SegmentedObject& o : rice::extract_objects(binary, filters)) {
        if (o.flag != rice::SegmentFlag::kept) continue;
        if (!rice::detect_single(o.contour, singles, sim_params.pixels_per_mm).single) continue;
        const rice::KernelMeasure m = rice::measure_kernel(grey, o.contour, o.area_px, measure);
        batch.add_grain(m.length_mm, rice::classify_by_length(m.length_mm, rule));
      }
      for (const auto& k : f.kernels) {
        if (k.status != rice::sim::TruthStatus::single) continue;
        truth_singles++;
        truth_broken += k.broken;
      }
    }
    const rice::BatchReport r = batch.close_batch(false);
    std::printf("kernels measured: %llu\n", static_cast<unsigned long long>(r.measured));
    std::printf("broken %% by count: %.2f +/- %.2f\n", r.broken_pct_count, r.interval.half_width);
    std::printf("truth: %.2f (%llu of %llu single kernels)\n", 100.0 * truth_broken / truth_singles, truth_broken,
                truth_singles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "measure-frames: %s\n", e.what());
    return 1;
  }
  return 0;
}
