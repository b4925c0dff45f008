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
      {"broken_pct_count_ci95", ReportValue::of(have ? r.interval.half_width : nan)},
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
  if (r.has_truth) {
    f.push_back({"truth_singles", ReportValue::of(r.truth.singles)});
    f.push_back({"truth_broken_count", ReportValue::of(r.truth.broken)});
    f.push_back({"truth_broken_pct_count", ReportValue::of(r.truth_broken_pct_count)});
  }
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
