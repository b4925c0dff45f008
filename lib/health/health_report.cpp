#include "health_report.h"

#include <algorithm>

#include "../io/json_writer.h"

namespace rice {

std::string health_to_json(const FrameHealth& h) {
  JsonLineWriter w;
  w.field("frame", static_cast<uint64_t>(h.frame));
  w.field("background_level", h.background_level, 5);
  w.field("background_reference", h.background_reference, 5);
  w.field("background_drift", h.background_drift, 4);
  w.field("kernel_brightness", h.kernel_brightness, 5);
  w.field("kernel_brightness_reference", h.kernel_brightness_reference, 5);
  w.field("kernel_brightness_ratio", h.kernel_brightness_ratio, 4);
  w.field("edge_width_px", h.edge_width_px, 4);
  w.field("edge_width_reference_px", h.edge_width_reference_px, 4);
  w.field("edge_width_ratio", h.edge_width_ratio, 4);
  w.field("kernels_per_frame", h.kernels_per_frame, 4);
  w.field("touching_share", h.touching_share, 4);
  w.field("frames_without_kernels", static_cast<uint64_t>(h.frames_without_kernels));
  w.field("dropped_frames", static_cast<uint64_t>(h.dropped_frames));
  w.field("dropped_frames_recent", static_cast<uint64_t>(h.dropped_frames_recent));
  std::string dirt = "[";
  for (size_t i = 0; i < h.glass_dirt.size(); ++i) {
    JsonLineWriter spot;
    spot.field("x", h.glass_dirt[i].x, 5).field("y", h.glass_dirt[i].y, 5);
    dirt += (i ? "," : "") + spot.str();
  }
  w.raw_field("glass_dirt", dirt + "]");
  std::string codes = "[";
  for (size_t i = 0; i < h.warnings.size(); ++i) codes += (i ? "," : "") + json_quote(h.warnings[i].code.c_str());
  w.raw_field("conditions", codes + "]");
  return w.str();
}

void HealthBatchSummary::add(const FrameHealth& frame) {
  ++frames_;
  latest_ = frame;
  for (const BatchWarning& w : frame.warnings) {
    auto seen = std::find_if(conditions_.begin(), conditions_.end(),
                             [&](const BatchWarning& c) { return c.code == w.code; });
    if (seen == conditions_.end())
      conditions_.push_back(w);
    else
      seen->message = w.message;
  }
}

void HealthBatchSummary::clear() {
  frames_ = 0;
  latest_ = FrameHealth{};
  conditions_.clear();
}

void append_health_fields(ReportFields& fields, const HealthBatchSummary& summary) {
  for (ReportField& f : fields) {
    if (f.value.kind != ReportValue::Kind::warnings) continue;
    for (const BatchWarning& c : summary.conditions()) f.value.warnings.push_back(c);
  }
  fields.push_back({"health", summary.empty() ? ReportValue::null_value() : ReportValue::json(health_to_json(summary.latest()))});
}

}  // namespace rice
