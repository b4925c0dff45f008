#include "rice-batch-figures.h"

#define RICE_BATCH_FIGURES_STRUCTURE_NAME "rice-batch-figures"

static void rice_batch_figures_meta_register(void) {
  static gsize done = 0;
  static const gchar* tags[] = {nullptr};  // no tags: every transform keeps it
  if (g_once_init_enter(&done)) {
    gst_meta_register_custom(RICE_BATCH_FIGURES_META_NAME, tags, nullptr, nullptr, nullptr);
    g_once_init_leave(&done, 1);
  }
}

gboolean rice_batch_figures_set(GstBuffer* buffer, const RiceBatchFigures& f) {
  rice_batch_figures_meta_register();
  GstCustomMeta* m = gst_buffer_get_custom_meta(buffer, RICE_BATCH_FIGURES_META_NAME);
  if (!m) m = gst_buffer_add_custom_meta(buffer, RICE_BATCH_FIGURES_META_NAME);
  if (!m) return FALSE;
  GstStructure* s = gst_custom_meta_get_structure(m);
  gst_structure_set_name(s, RICE_BATCH_FIGURES_STRUCTURE_NAME);
  gst_structure_set(s, "has-batch", G_TYPE_BOOLEAN, (gboolean)f.has_batch, "batch", G_TYPE_UINT64, f.batch,
                    "kernels", G_TYPE_UINT64, f.kernels, "broken-pct", G_TYPE_DOUBLE, f.broken_pct,
                    "broken-pct-ci95", G_TYPE_DOUBLE, f.broken_pct_ci95, "partial", G_TYPE_BOOLEAN,
                    (gboolean)f.partial, "kernels-in-progress", G_TYPE_UINT64, f.kernels_in_progress, "warnings",
                    G_TYPE_STRING, f.warnings.c_str(), nullptr);
  return TRUE;
}

gboolean rice_batch_figures_get(GstBuffer* buffer, RiceBatchFigures* f) {
  rice_batch_figures_meta_register();
  GstCustomMeta* m = gst_buffer_get_custom_meta(buffer, RICE_BATCH_FIGURES_META_NAME);
  if (!m) return FALSE;
  const GstStructure* s = gst_custom_meta_get_structure(m);
  *f = RiceBatchFigures{};
  gboolean has_batch = FALSE, partial = FALSE;
  gst_structure_get_boolean(s, "has-batch", &has_batch);
  gst_structure_get_boolean(s, "partial", &partial);
  f->has_batch = has_batch;
  f->partial = partial;
  gst_structure_get_uint64(s, "batch", &f->batch);
  gst_structure_get_uint64(s, "kernels", &f->kernels);
  gst_structure_get_uint64(s, "kernels-in-progress", &f->kernels_in_progress);
  gst_structure_get_double(s, "broken-pct", &f->broken_pct);
  gst_structure_get_double(s, "broken-pct-ci95", &f->broken_pct_ci95);
  if (const gchar* w = gst_structure_get_string(s, "warnings")) f->warnings = w;
  return TRUE;
}
