#include "report_fields.h"

#include <cmath>

namespace rice {

ReportValue ReportValue::of(bool v) {
  ReportValue r;
  r.kind = Kind::boolean;
  r.boolean = v;
  return r;
}
ReportValue ReportValue::of(int64_t v) {
  ReportValue r;
  r.kind = Kind::integer;
  r.integer = v;
  return r;
}
ReportValue ReportValue::of(uint64_t v) {
  ReportValue r;
  r.kind = Kind::unsigned_integer;
  r.unsigned_integer = v;
  return r;
}
ReportValue ReportValue::of(double v) {
  ReportValue r;
  if (std::isfinite(v)) {
    r.kind = Kind::real;
    r.real = v;
  }
  return r;
}
ReportValue ReportValue::of(const char* v) {
  ReportValue r;
  if (v) {
    r.kind = Kind::string;
    r.string = v;
  }
  return r;
}
ReportValue ReportValue::timestamp_ns(int64_t v) { return v < 0 ? null_value() : of(v); }
ReportValue ReportValue::of(const std::vector<double>& v) {
  ReportValue r;
  r.kind = Kind::real_array;
  r.reals = v;
  return r;
}
ReportValue ReportValue::of(const std::vector<uint64_t>& v) {
  ReportValue r;
  r.kind = Kind::unsigned_array;
  r.unsigneds = v;
  return r;
}

ReportValue ReportValue::json(const std::string& encoded) {
  ReportValue r;
  r.kind = Kind::json;
  r.string = encoded;
  return r;
}

ReportValue ReportValue::of(const std::vector<BatchWarning>& v) {
  ReportValue r;
  r.kind = Kind::warnings;
  r.warnings = v;
  return r;
}

ReportFields batch_report_fields(const BatchReport& r) {
  const bool have = r.measured > 0;
  const double nan = not_measured();
  ReportFields f = {
      {"batch", ReportValue::of(r.batch)},
      {"partial", ReportValue::of(r.partial)},
      {"frames", ReportValue::of(r.frames)},
      {"objects", ReportValue::of(r.counts.objects)},
      {"singles", ReportValue::of(r.measured)},
      {"broken_count", ReportValue::of(r.broken_count)},
      {"broken_pct_count", ReportValue::of(r.broken_pct_count)},
      {"broken_pct_count_ci95", ReportValue::of(have ? r.interval.wilson_half_width : nan)},
      {"broken_pct_count_wilson_low", ReportValue::of(have ? r.interval.wilson_low : nan)},
      {"broken_pct_count_wilson_high", ReportValue::of(have ? r.interval.wilson_high : nan)},
      {"mean_length_mm", ReportValue::of(r.mean_length_mm)},
      {"median_length_mm", ReportValue::of(r.median_length_mm)},
      {"threshold_mm", ReportValue::of(r.threshold_mm)},
      {"first_pts_ns", ReportValue::timestamp_ns(r.first_pts_ns)},
      {"last_pts_ns", ReportValue::timestamp_ns(r.last_pts_ns)},
      {"touching", ReportValue::of(r.counts.touching)},
      {"edge", ReportValue::of(r.counts.edge)},
      {"clump", ReportValue::of(r.counts.clump)},
      {"dust", ReportValue::of(r.counts.dust)},
  };
  f.push_back({"head_length_mm", ReportValue::of(r.head_length_mm)});
  f.push_back({"head_length_settled", ReportValue::of(r.head_length_settled)});
  f.push_back({"singles_max_length_mm", ReportValue::of(r.singles_max_length_mm)});
  f.push_back({"singles_max_width_mm", ReportValue::of(r.singles_max_width_mm)});
  f.push_back({"singles_limits_learned", ReportValue::of(r.singles_limits_learned)});
  f.push_back({"mass_model", ReportValue::of(to_string(r.mass_model))});
  f.push_back({"mass_mg", ReportValue::of(r.mass_mg)});
  f.push_back({"broken_pct_mass", ReportValue::of(r.by_mass.pct)});
  f.push_back({"broken_pct_mass_ci95", ReportValue::of(r.by_mass.wilson_half_width)});
  f.push_back({"broken_pct_mass_ci95_low", ReportValue::of(r.by_mass.wilson_low)});
  f.push_back({"broken_pct_mass_ci95_high", ReportValue::of(r.by_mass.wilson_high)});
  f.push_back({"bias_correction", ReportValue::of(to_string(r.bias_correction))});
  f.push_back({"broken_pct_count_corrected", ReportValue::of(r.by_count_corrected.pct)});
  f.push_back({"broken_pct_count_corrected_ci95", ReportValue::of(r.by_count_corrected.wilson_half_width)});
  f.push_back({"broken_pct_count_corrected_ci95_low", ReportValue::of(r.by_count_corrected.wilson_low)});
  f.push_back({"broken_pct_count_corrected_ci95_high", ReportValue::of(r.by_count_corrected.wilson_high)});
  f.push_back({"broken_pct_count_corrected_ci95_model", ReportValue::of(r.by_count_corrected.model_half_width)});
  f.push_back({"broken_pct_mass_corrected", ReportValue::of(r.by_mass_corrected.pct)});
  f.push_back({"broken_pct_mass_corrected_ci95", ReportValue::of(r.by_mass_corrected.wilson_half_width)});
  f.push_back({"broken_pct_mass_corrected_ci95_low", ReportValue::of(r.by_mass_corrected.wilson_low)});
  f.push_back({"broken_pct_mass_corrected_ci95_high", ReportValue::of(r.by_mass_corrected.wilson_high)});
  f.push_back({"broken_pct_mass_corrected_ci95_model", ReportValue::of(r.by_mass_corrected.model_half_width)});
  f.push_back({"band_edges", ReportValue::of(r.bands.edges)});
  f.push_back({"band_pct_count", ReportValue::of(r.bands.pct_count)});
  f.push_back({"band_pct_mass", ReportValue::of(r.bands.pct_mass)});
  f.push_back({"length_histogram_bin_mm", ReportValue::of(r.histogram_bin_mm)});
  f.push_back({"length_histogram", ReportValue::of(r.length_histogram)});
  f.push_back({"rolling_batches", ReportValue::of(r.rolling_batches)});
  f.push_back({"rolling_singles", ReportValue::of(r.rolling_singles)});
  f.push_back({"rolling_broken_pct_count", ReportValue::of(r.rolling_broken_pct_count)});
  f.push_back({"rolling_broken_pct_count_ci95", ReportValue::of(r.rolling_broken_pct_count_ci95)});
  f.push_back({"rolling_broken_pct_mass", ReportValue::of(r.rolling_broken_pct_mass)});
  f.push_back({"kernels_needed", ReportValue::of(r.kernels_needed)});
  f.push_back({"warning", ReportValue::text_or_null(r.warning)});
  f.push_back({"warnings", ReportValue::of(r.checks.warnings)});
  f.push_back({"rejected_pct", ReportValue::of(r.checks.rejected_pct)});
  f.push_back({"median_width_mm", ReportValue::of(r.checks.median_width_mm)});
  f.push_back({"width_ashman_d", ReportValue::of(r.checks.width_fit.ashman_d)});
  return f;
}

ReportFields object_record_fields(const ObjectRecord& o) {
  return {
      {"frame", ReportValue::of(o.frame)},
      {"pts_ns", ReportValue::timestamp_ns(o.pts_ns)},
      {"id", ReportValue::of(static_cast<uint64_t>(o.id))},
      {"x", ReportValue::of(o.x)},
      {"y", ReportValue::of(o.y)},
      {"status", ReportValue::of(to_string(o.status))},
      {"length_mm", ReportValue::of(o.length_mm)},
      {"width_mm", ReportValue::of(o.width_mm)},
      {"area_mm2", ReportValue::of(o.area_mm2)},
      {"class", ReportValue::of(o.grain_class == GrainClass::unknown ? nullptr : to_string(o.grain_class))},
      {"p_broken", ReportValue::of(o.p_broken)},
  };
}

}  // namespace rice
