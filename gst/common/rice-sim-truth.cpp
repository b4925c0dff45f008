#include "rice-sim-truth.h"

#include <cstring>

#include "meta/rice-frame-meta-impl.h"

namespace {

constexpr double kDegreesPerRadian = 180.0 / G_PI;

GstStructure* kernel_structure(const rice::sim::KernelTruthRecord& r) {
  const rice::sim::KernelTruth& k = r.kernel;
  GstStructure* s = gst_structure_new(
      "rice-sim-kernel", "id", G_TYPE_INT, k.id, "length-mm", G_TYPE_DOUBLE, k.length_mm, "width-mm", G_TYPE_DOUBLE,
      k.width_mm, "area-mm2", G_TYPE_DOUBLE, k.area_mm2, "mass-mg", G_TYPE_DOUBLE, r.mass_mg, "broken",
      G_TYPE_BOOLEAN, (gboolean)k.broken, "status", G_TYPE_STRING, rice::sim::to_string(k.status), "x",
      G_TYPE_DOUBLE, k.centroid_px.x, "y", G_TYPE_DOUBLE, k.centroid_px.y, "tilt-deg", G_TYPE_DOUBLE,
      k.tilt_rad * kDegreesPerRadian, nullptr);
  if (!r.variety.empty())
    gst_structure_set(s, "variety", G_TYPE_STRING, r.variety.c_str(), "parent-length-mm", G_TYPE_DOUBLE,
                      k.parent_length_mm, nullptr);
  return s;
}

rice::sim::TruthStatus status_named(const char* name) {
  for (auto status : {rice::sim::TruthStatus::single, rice::sim::TruthStatus::touching, rice::sim::TruthStatus::edge})
    if (name && std::strcmp(name, rice::sim::to_string(status)) == 0) return status;
  return rice::sim::TruthStatus::touching;  // unknown: not a single
}

rice::sim::KernelTruthRecord kernel_record(const GstStructure* s) {
  rice::sim::KernelTruthRecord r;
  rice::sim::KernelTruth& k = r.kernel;
  gboolean broken = FALSE;
  double tilt_deg = 0.0;
  gst_structure_get_int(s, "id", &k.id);
  gst_structure_get_double(s, "length-mm", &k.length_mm);
  gst_structure_get_double(s, "width-mm", &k.width_mm);
  gst_structure_get_double(s, "area-mm2", &k.area_mm2);
  gst_structure_get_double(s, "mass-mg", &r.mass_mg);
  gst_structure_get_boolean(s, "broken", &broken);
  gst_structure_get_double(s, "x", &k.centroid_px.x);
  gst_structure_get_double(s, "y", &k.centroid_px.y);
  gst_structure_get_double(s, "tilt-deg", &tilt_deg);
  gst_structure_get_double(s, "parent-length-mm", &k.parent_length_mm);
  k.broken = broken;
  k.tilt_rad = tilt_deg / kDegreesPerRadian;
  k.status = status_named(gst_structure_get_string(s, "status"));
  if (const char* variety = gst_structure_get_string(s, "variety")) r.variety = variety;
  return r;
}

}  // namespace

gboolean rice_sim_truth_set(GstBuffer* buffer, const rice::sim::FrameTruth& truth) {
  GstStructure* s = rice_buffer_add_sim_truth(buffer);
  if (!s) return FALSE;
  const rice::sim::FrameTruthCounts& c = truth.counts;
  GValue kernels = G_VALUE_INIT;
  gst_value_list_init(&kernels, (guint)truth.kernels.size());
  for (const rice::sim::KernelTruthRecord& r : truth.kernels) {
    GValue v = G_VALUE_INIT;
    g_value_init(&v, GST_TYPE_STRUCTURE);
    g_value_take_boxed(&v, kernel_structure(r));
    gst_value_list_append_and_take_value(&kernels, &v);
  }
  gst_structure_set(s, "singles", G_TYPE_UINT, (guint)c.singles, "broken-singles", G_TYPE_UINT, (guint)c.broken,
                    "singles-mass-mg", G_TYPE_DOUBLE, c.singles_mass_mg, "broken-singles-mass-mg", G_TYPE_DOUBLE,
                    c.broken_mass_mg, "population", G_TYPE_UINT, (guint)c.population, "population-broken",
                    G_TYPE_UINT, (guint)c.population_broken, "population-mass-mg", G_TYPE_DOUBLE,
                    c.population_mass_mg, "population-broken-mass-mg", G_TYPE_DOUBLE, c.population_broken_mass_mg,
                    nullptr);
  gst_structure_take_value(s, "kernels", &kernels);
  return TRUE;
}

namespace {

void read_counts(const GstStructure* s, rice::sim::FrameTruthCounts* counts) {
  rice::sim::FrameTruthCounts& c = *counts;
  c = rice::sim::FrameTruthCounts{};
  guint singles = 0, broken = 0, population = 0, population_broken = 0;
  gst_structure_get_uint(s, "singles", &singles);
  gst_structure_get_uint(s, "broken-singles", &broken);
  gst_structure_get_uint(s, "population", &population);
  gst_structure_get_uint(s, "population-broken", &population_broken);
  gst_structure_get_double(s, "singles-mass-mg", &c.singles_mass_mg);
  gst_structure_get_double(s, "broken-singles-mass-mg", &c.broken_mass_mg);
  gst_structure_get_double(s, "population-mass-mg", &c.population_mass_mg);
  gst_structure_get_double(s, "population-broken-mass-mg", &c.population_broken_mass_mg);
  c.singles = singles;
  c.broken = broken;
  c.population = population;
  c.population_broken = population_broken;
}

}  // namespace

gboolean rice_sim_truth_get_counts(GstBuffer* buffer, rice::sim::FrameTruthCounts* counts) {
  const GstStructure* s = rice_buffer_get_sim_truth(buffer);
  if (!s) return FALSE;
  read_counts(s, counts);
  return TRUE;
}

gboolean rice_sim_truth_get(GstBuffer* buffer, rice::sim::FrameTruth* truth) {
  const GstStructure* s = rice_buffer_get_sim_truth(buffer);
  if (!s) return FALSE;
  *truth = rice::sim::FrameTruth{};
  read_counts(s, &truth->counts);
  if (const GValue* list = gst_structure_get_value(s, "kernels")) {
    for (guint i = 0; i < gst_value_list_get_size(list); ++i) {
      const GValue* v = gst_value_list_get_value(list, i);
      if (GST_VALUE_HOLDS_STRUCTURE(v)) truth->kernels.push_back(kernel_record(gst_value_get_structure(v)));
    }
  }
  return TRUE;
}
