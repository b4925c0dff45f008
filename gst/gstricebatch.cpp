/**
 * SECTION:element-ricebatch
 * @title: ricebatch
 *
 * Gathers the classified single kernels into batches and reports broken % by
 * count with its 95 % sampling interval (thesis §4.1), mean and median
 * length. A batch closes at the end of the frame in which it reached
 * batch-grains measured kernels or spanned batch-seconds; at end of stream the
 * batch in progress is reported with "partial": true.
 *
 * Each batch is one JSON line in report-location and an element message
 * "rice-batch" on the bus with the same fields (null fields left out) plus
 * timestamp, stream-time and running-time of the batch's last frame. Every
 * object of every frame is one JSON line in grains-location. Each frame's
 * object lines and each batch line go to disk in one write of whole lines
 * (lib/io/line_file.h): a killed pipeline loses at most the batch in progress
 * and leaves no half line. Field names: docs/reports.md; faults:
 * docs/robustness.md.
 *
 * The files are written by a thread of ricebatch's own
 * (common/rice-report-writer.h), so that a slow disk
 * never holds up the streaming thread of a live camera; a batch's bus message
 * is posted once its line is on disk, and the batch in progress at end of
 * stream is written before EOS passes on. A write that fails (a full disk) is
 * an element error naming the file, the file cut back to its last whole
 * line. Every buffer leaves with the latest batch figures attached
 * (RICE_BATCH_FIGURES_META_NAME, for riceoverlay), and each batch line also
 * goes downstream, as it is written, in a "rice-batch-line" event
 * (common/rice-batch-line-event.h, for ricepublish).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 -q ricesimsrc num-buffers=400 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=2000 report-location=/dev/stdout grains-location=grains.jsonl ! fakesink
 * ]|
 */
#include "gstricebatch.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/rice-batch-figures.h"
#include "common/rice-batch-line-event.h"
#include "common/rice-element.h"
#include "common/rice-report-structure.h"
#include "common/rice-report-writer.h"
#include "common/rice-settings.h"
#include "common/rice-sim-truth.h"
#include "common/rice-warning-message.h"
#include "health/health_report.h"
#include "io/line_file.h"
#include "io/report_csv.h"
#include "io/report_json.h"
#include "meta/rice-frame-meta-impl.h"
#include "sim/batch_truth.h"
#include "meta/rice-health-meta.h"
#include "stats/band_edges.h"
#include "stats/batch_stats.h"
#include "stats/warning_tracker.h"

GST_DEBUG_CATEGORY_STATIC(rice_batch_debug);
#define GST_CAT_DEFAULT rice_batch_debug

enum {
  PROP_0, PROP_BATCH_GRAINS, PROP_BATCH_SECONDS, PROP_REPORT_LOCATION, PROP_GRAINS_LOCATION, PROP_CSV_LOCATION,
  PROP_MASS_MODEL, PROP_MASS_A, PROP_MASS_B, PROP_MASS_A_BROKEN, PROP_MASS_B_BROKEN, PROP_MASS_A_HEAD,
  PROP_MASS_B_HEAD, PROP_MASS_MODEL_FILE, PROP_BIAS_CORRECTION, PROP_VISIBILITY_MODEL_FILE, PROP_BAND_EDGES,
  PROP_HISTOGRAM_BIN_MM, PROP_ROLLING_BATCHES, PROP_TARGET_CI95
};

#define GST_TYPE_RICE_MASS_MODEL (gst_rice_mass_model_get_type())
static GType gst_rice_mass_model_get_type(void) {
  static GType type = 0;
  static const GEnumValue values[] = {
      {(gint)rice::MassModelKind::both, "One line for every kernel (Table 4.10 'Both')", "both"},
      {(gint)rice::MassModelKind::by_class, "The broken line for broken kernels, the head line for head kernels",
       "by-class"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&type)) g_once_init_leave(&type, g_enum_register_static("GstRiceMassModel", values));
  return type;
}

#define GST_TYPE_RICE_BIAS_CORRECTION (gst_rice_bias_correction_get_type())
static GType gst_rice_bias_correction_get_type(void) {
  static GType type = 0;
  static const GEnumValue values[] = {
      {(gint)rice::BiasCorrection::none, "No correction (the thesis's field trial, chapter 6)", "none"},
      {(gint)rice::BiasCorrection::bayes, "Bayes correction with p(v|l) from visibility-model-file (eq. 4.6-4.10)",
       "bayes"},
      {(gint)rice::BiasCorrection::miles_lantuejoul, "Frame-edge term only, from each kernel's extents (eq. 2.23)",
       "miles-lantuejoul"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&type)) g_once_init_leave(&type, g_enum_register_static("GstRiceBiasCorrection", values));
  return type;
}

constexpr guint64 kDefaultBatchGrains = 25000;  // the batch size of a mill's laboratory sample

// One stream's batches: the accumulators, the open report files and their writer thread.
struct BatchState {
  std::unique_ptr<rice::BatchAccumulator> accumulator;
  rice::sim::BatchTruthAccumulator truth;  // the simulator's truth over the same frames, when the stream has it
  std::unique_ptr<rice::LineFile> report, grains, csv;  // closed after the writer is drained
  bool csv_header_written = false;
  guint64 frames_seen = 0;
  GstClockTime last_pts = GST_CLOCK_TIME_NONE;
  RiceBatchFigures latest;  // attached to every buffer passed on (riceoverlay draws them)
  rice::WarningTracker warnings;         // which batch warnings are on, to post each start and end once
  rice::HealthBatchSummary health;       // ricehealth's figures over the batch's frames (it posts their changes)
  std::unique_ptr<RiceReportWriter> writer;  // destroyed (drained) before the files close
};

// Copied once, in start(): no property changes while running.
struct BatchSettings {
  guint64 batch_grains = kDefaultBatchGrains;
  gdouble batch_seconds = 0.0;
  std::string report_location, grains_location, csv_location;  // empty: none
  rice::BatchParams params;  // mass model, correction, bands, histogram, rolling, target
  std::string mass_model_file, visibility_model_file;
  std::string band_edges = rice::format_band_edges(rice::BatchParams().band_edges);  // as the user wrote them
};

struct _GstRiceBatch {
  GstRiceStage parent;
  BatchSettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<BatchState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceBatch, gst_rice_batch, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(ricebatch, "ricebatch", GST_RANK_NONE, GST_TYPE_RICE_BATCH);

static void gst_rice_batch_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceBatch* self = GST_RICE_BATCH(object);
  GST_OBJECT_LOCK(self);
  BatchSettings& s = self->settings;
  switch (prop_id) {
    case PROP_BATCH_GRAINS: s.batch_grains = g_value_get_uint64(value); break;
    case PROP_BATCH_SECONDS: s.batch_seconds = g_value_get_double(value); break;
    case PROP_REPORT_LOCATION:
      s.report_location = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    case PROP_GRAINS_LOCATION:
      s.grains_location = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    case PROP_CSV_LOCATION:
      s.csv_location = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    case PROP_MASS_MODEL: s.params.mass_model.kind = (rice::MassModelKind)g_value_get_enum(value); break;
    case PROP_MASS_A: s.params.mass_model.both.a = g_value_get_double(value); break;
    case PROP_MASS_B: s.params.mass_model.both.b = g_value_get_double(value); break;
    case PROP_MASS_A_BROKEN: s.params.mass_model.broken.a = g_value_get_double(value); break;
    case PROP_MASS_B_BROKEN: s.params.mass_model.broken.b = g_value_get_double(value); break;
    case PROP_MASS_A_HEAD: s.params.mass_model.head.a = g_value_get_double(value); break;
    case PROP_MASS_B_HEAD: s.params.mass_model.head.b = g_value_get_double(value); break;
    case PROP_MASS_MODEL_FILE:
      s.mass_model_file = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    case PROP_BIAS_CORRECTION:
      s.params.bias_correction = (rice::BiasCorrection)g_value_get_enum(value);
      break;
    case PROP_VISIBILITY_MODEL_FILE:
      s.visibility_model_file = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    case PROP_BAND_EDGES: {
      std::vector<double> edges;
      std::string error;
      if (!rice::parse_band_edges(g_value_get_string(value) ? g_value_get_string(value) : "", edges, error)) {
        GST_OBJECT_UNLOCK(self);
        RICE_WARN_REFUSED(self, "band-edges", "%s (kept %s)", error.c_str(), s.band_edges.c_str());
        return;
      }
      s.params.band_edges = edges;
      s.band_edges = g_value_get_string(value) ? g_value_get_string(value) : "";
      break;
    }
    case PROP_HISTOGRAM_BIN_MM: s.params.histogram_bin_mm = g_value_get_double(value); break;
    case PROP_ROLLING_BATCHES: s.params.rolling_batches = g_value_get_uint(value); break;
    case PROP_TARGET_CI95: s.params.target_half_width_pct = g_value_get_double(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void set_string(GValue* value, const std::string& field) {
  g_value_set_string(value, field.empty() ? nullptr : field.c_str());
}

static void gst_rice_batch_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceBatch* self = GST_RICE_BATCH(object);
  GST_OBJECT_LOCK(self);
  const BatchSettings& s = self->settings;
  switch (prop_id) {
    case PROP_BATCH_GRAINS: g_value_set_uint64(value, s.batch_grains); break;
    case PROP_BATCH_SECONDS: g_value_set_double(value, s.batch_seconds); break;
    case PROP_REPORT_LOCATION: set_string(value, s.report_location); break;
    case PROP_GRAINS_LOCATION: set_string(value, s.grains_location); break;
    case PROP_CSV_LOCATION: set_string(value, s.csv_location); break;
    case PROP_MASS_MODEL: g_value_set_enum(value, (gint)s.params.mass_model.kind); break;
    case PROP_MASS_A: g_value_set_double(value, s.params.mass_model.both.a); break;
    case PROP_MASS_B: g_value_set_double(value, s.params.mass_model.both.b); break;
    case PROP_MASS_A_BROKEN: g_value_set_double(value, s.params.mass_model.broken.a); break;
    case PROP_MASS_B_BROKEN: g_value_set_double(value, s.params.mass_model.broken.b); break;
    case PROP_MASS_A_HEAD: g_value_set_double(value, s.params.mass_model.head.a); break;
    case PROP_MASS_B_HEAD: g_value_set_double(value, s.params.mass_model.head.b); break;
    case PROP_MASS_MODEL_FILE: set_string(value, s.mass_model_file); break;
    case PROP_BIAS_CORRECTION: g_value_set_enum(value, (gint)s.params.bias_correction); break;
    case PROP_VISIBILITY_MODEL_FILE: set_string(value, s.visibility_model_file); break;
    case PROP_BAND_EDGES: set_string(value, s.band_edges); break;
    case PROP_HISTOGRAM_BIN_MM: g_value_set_double(value, s.params.histogram_bin_mm); break;
    case PROP_ROLLING_BATCHES: g_value_set_uint(value, (guint)s.params.rolling_batches); break;
    case PROP_TARGET_CI95: g_value_set_double(value, s.params.target_half_width_pct); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static std::unique_ptr<rice::LineFile> open_for_writing(GstRiceBatch* self, const std::string& location,
                                                        const char* property) {
  try {
    return std::make_unique<rice::LineFile>(location);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, OPEN_WRITE, ("%s (property %s)", e.what(), property), (nullptr));
    return nullptr;
  }
}

static gboolean gst_rice_batch_start(GstBaseTransform* trans) {
  GstRiceBatch* self = GST_RICE_BATCH(trans);
  const BatchSettings settings = rice_settings_copy(self, self->settings);
  rice::BatchParams params = settings.params;
  params.batch_grains = settings.batch_grains;
  params.batch_seconds = settings.batch_seconds;
  const std::string& mass_model_file = settings.mass_model_file;
  const std::string& visibility_model_file = settings.visibility_model_file;

  auto st = std::make_unique<BatchState>();
  gboolean ok = TRUE;
  try {
    // A model file replaces the lines set by properties.
    if (!mass_model_file.empty()) params.mass_model = rice::load_mass_model(mass_model_file);
    if (params.bias_correction == rice::BiasCorrection::bayes) {
      if (visibility_model_file.empty())
        throw std::runtime_error("bias-correction=bayes needs visibility-model-file (made by rice-visibility)");
      params.visibility = rice::load_visibility_model(visibility_model_file);
      const rice::VisibilityModel& v = params.visibility;
      if (v.bin_kernels.empty() && v.var_intercept == 0.0 && v.var_slope == 0.0)
        GST_ELEMENT_WARNING(self, LIBRARY, SETTINGS,
                            ("Visibility model file %s carries no fit uncertainty", visibility_model_file.c_str()),
                            ("the corrected figures' intervals leave out the model term (..._ci95_model = 0); "
                             "refit it with rice-visibility"));
    }
    st->accumulator = std::make_unique<rice::BatchAccumulator>(params);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Invalid batch settings: %s", e.what()), (nullptr));
    ok = FALSE;
  }
  if (ok && !settings.report_location.empty()) {
    st->report = open_for_writing(self, settings.report_location, "report-location");
    ok = st->report != nullptr;
  }
  if (ok && !settings.grains_location.empty()) {
    st->grains = open_for_writing(self, settings.grains_location, "grains-location");
    ok = st->grains != nullptr;
  }
  if (ok && !settings.csv_location.empty()) {
    st->csv = open_for_writing(self, settings.csv_location, "csv-location");
    ok = st->csv != nullptr;
  }
  if (!ok) return FALSE;
  st->writer = std::make_unique<RiceReportWriter>(GST_ELEMENT(self));
  self->state = std::move(st);
  return TRUE;
}

// Each batch warning is posted when it starts (a GstMessage warning and a "rice-warning" element message,
// state "started") and when it ends ("rice-warning", state "ended"), after the batch line that shows it.
static void post_warning_changes(GstRiceBatch* self, const std::vector<rice::WarningChange>& changes,
                                 guint64 batch) {
  BatchState* st = self->state.get();
  for (const rice::WarningChange& c : changes) {
    const RiceWarningMessages m = rice_warning_messages(GST_BASE_TRANSFORM(self), GST_CAT_DEFAULT, c,
                                                        RiceWarningPlace::batch, batch, st->last_pts);
    if (m.warning) st->writer->write(nullptr, {}, "warning", m.warning);
    st->writer->write(nullptr, {}, "warning", m.element);
  }
}

static void emit_batch(GstRiceBatch* self, bool partial) {
  BatchState* st = self->state.get();
  const rice::BatchReport report = st->accumulator->close_batch(partial);
  rice::ReportFields fields = rice::batch_report_fields(report);
  rice::append_health_fields(fields, st->health);
  if (st->truth.has_truth()) rice::sim::append_truth_fields(fields, st->truth.close());
  st->latest.has_batch = true;
  st->latest.batch = report.batch;
  st->latest.kernels = report.measured;
  st->latest.broken_pct = report.broken_pct_count;
  st->latest.broken_pct_ci95 = report.measured > 0 ? report.interval.wilson_half_width : NAN;
  st->latest.partial = partial;
  st->latest.warnings.clear();
  for (const rice::BatchWarning& w : report.checks.warnings)
    st->latest.warnings += (st->latest.warnings.empty() ? "" : ", ") + w.code;
  for (const rice::BatchWarning& w : st->health.conditions())
    st->latest.warnings += (st->latest.warnings.empty() ? "" : ", ") + w.code;
  st->health.clear();
  if (st->csv) {
    std::vector<std::string> csv_lines;
    if (!st->csv_header_written) csv_lines.push_back(rice::csv_header(fields));
    st->csv_header_written = true;
    csv_lines.push_back(rice::csv_row(fields));
    st->writer->write(st->csv.get(), std::move(csv_lines), "CSV line");
  }

  GstStructure* s = gst_structure_new_empty("rice-batch");
  rice_structure_set_report_fields(s, fields);
  rice_structure_set_times(GST_BASE_TRANSFORM(self), s, st->last_pts);
  // The message goes out once the report line is on disk.
  const std::string line = rice::to_json_line(fields);
  st->writer->write(st->report.get(), {line}, "batch report line",
              gst_message_new_element(GST_OBJECT(self), s));
  // The same line downstream, for ricepublish (common/rice-batch-line-event.h).
  RiceBatchLine batch_line;
  batch_line.batch = report.batch;
  batch_line.partial = partial;
  batch_line.json = line;
  gst_pad_push_event(GST_BASE_TRANSFORM_SRC_PAD(self), rice_batch_line_event_new(batch_line));
  post_warning_changes(self, st->warnings.update(report.checks.warnings), report.batch);
  GST_INFO_OBJECT(self, "batch %" G_GUINT64_FORMAT ": %" G_GUINT64_FORMAT " kernels, %.2f %% broken",
                  report.batch, report.measured, report.broken_pct_count);
}

static GstFlowReturn gst_rice_batch_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceBatch* self = GST_RICE_BATCH(stage);
  BatchState* st = self->state.get();
  RiceFrameMeta* meta = (RiceFrameMeta*)gst_buffer_get_meta(buffer, rice_frame_meta_api_get_type());
  if (!meta || !meta->frame) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("ricebatch needs the objects found by ricesegment upstream"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  const RiceFrame* frame = meta->frame;
  if (!(frame->stages & RICE_STAGE_CLASSIFY)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("ricebatch needs classified kernels: put riceclassify upstream of it"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  const int64_t pts_ns = GST_CLOCK_TIME_IS_VALID(pts) ? (int64_t)pts : -1;
  st->last_pts = pts;
  st->accumulator->set_threshold_mm(frame->threshold_mm);
  st->accumulator->set_head_length_mm(frame->head_length_mm);
  st->accumulator->set_head_length_settled(frame->head_length_settled != 0);
  st->accumulator->set_singles_limits(frame->singles_max_length_mm, frame->singles_max_width_mm,
                                      frame->singles_limits_learned != 0);
  st->accumulator->begin_frame(pts_ns, frame->width, frame->height);

  rice::FrameObjectCounts counts;
  std::vector<std::string> object_lines;
  for (guint i = 0; i < frame->n_objects; ++i) {
    const RiceObject* o = &frame->objects[i];
    counts.objects++;
    switch (o->status) {
      case RICE_OBJECT_STATUS_SINGLE: counts.singles++; break;
      case RICE_OBJECT_STATUS_TOUCHING: counts.touching++; break;
      case RICE_OBJECT_STATUS_EDGE: counts.edge++; break;
      case RICE_OBJECT_STATUS_CLUMP: counts.clump++; break;
      case RICE_OBJECT_STATUS_DUST: counts.dust++; break;
      default: break;
    }
    if (o->status == RICE_OBJECT_STATUS_SINGLE) {
      rice::GrainSample g;
      g.length_mm = o->length_mm;
      g.width_mm = o->width_mm;
      g.area_mm2 = o->area_mm2;
      g.grain_class = rice_object_class(o);
      g.by_length_rule = frame->classes_by_length != 0;
      g.bbox_width_px = o->bbox_width;
      g.bbox_height_px = o->bbox_height;
      st->accumulator->add_grain(g);
    }
    if (st->grains) object_lines.push_back(rice::object_record_to_json(rice_object_record(frame, o, pts_ns)));
  }
  st->accumulator->add_counts(counts);
  if (const rice::FrameHealth* health = rice_buffer_get_health(buffer)) st->health.add(*health);
  rice::sim::FrameTruthCounts truth;
  if (rice_sim_truth_get_counts(buffer, &truth)) st->truth.add(truth);
  if (st->grains) st->writer->write(st->grains.get(), std::move(object_lines), "object lines");
  st->frames_seen++;
  if (st->accumulator->full()) emit_batch(self, false);
  st->latest.kernels_in_progress = st->accumulator->grains_in_batch();
  rice_batch_figures_set(buffer, st->latest);
  // A report file that could not be written stops the stream (the error is on the bus).
  return st->writer->failed() ? GST_FLOW_ERROR : GST_FLOW_OK;
}

static gboolean gst_rice_batch_sink_event(GstBaseTransform* trans, GstEvent* event) {
  GstRiceBatch* self = GST_RICE_BATCH(trans);
  if (GST_EVENT_TYPE(event) == GST_EVENT_EOS && self->state) {
    if (!self->state->accumulator->empty()) emit_batch(self, true);
    // The stream is over: every condition still on ends with it.
    const guint64 closed = self->state->accumulator->batches_closed();
    post_warning_changes(self, self->state->warnings.end_all(), closed > 0 ? closed - 1 : 0);
    self->state->writer->drain();  // every line on disk, every message posted, before EOS passes on
  }
  return GST_BASE_TRANSFORM_CLASS(gst_rice_batch_parent_class)->sink_event(trans, event);
}

static gboolean gst_rice_batch_stop(GstBaseTransform* trans) {
  GstRiceBatch* self = GST_RICE_BATCH(trans);
  if (self->state) {
    self->state->writer.reset();  // writes what is still queued
    self->state.reset();          // closes the files
  }
  return TRUE;
}

static void gst_rice_batch_finalize(GObject* object) {
  GstRiceBatch* self = GST_RICE_BATCH(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_batch_parent_class)->finalize(object);
}

static void gst_rice_batch_class_init(GstRiceBatchClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  gobject_class->set_property = gst_rice_batch_set_property;
  gobject_class->get_property = gst_rice_batch_get_property;
  gobject_class->finalize = gst_rice_batch_finalize;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  g_object_class_install_property(
      gobject_class, PROP_BATCH_GRAINS,
      g_param_spec_uint64("batch-grains", "Batch size (kernels)",
                          "Close a batch once it holds this many measured single kernels; 0: no count limit",
                          0, G_MAXUINT64, kDefaultBatchGrains, flags));
  g_object_class_install_property(
      gobject_class, PROP_BATCH_SECONDS,
      g_param_spec_double("batch-seconds", "Batch duration (s)",
                          "Close a batch once its frames span this many seconds; 0: no time limit",
                          0.0, 1e9, 0.0, flags));
  g_object_class_install_property(
      gobject_class, PROP_REPORT_LOCATION,
      g_param_spec_string("report-location", "Batch report file",
                          "File that receives one JSON line per batch (/dev/stdout to print); unset: none",
                          nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_GRAINS_LOCATION,
      g_param_spec_string("grains-location", "Object report file",
                          "File that receives one JSON line per object of every frame; unset: none", nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_CSV_LOCATION,
      g_param_spec_string("csv-location", "Batch report CSV file",
                          "File that receives the batch lines as CSV, a header row first; unset: none",
                          nullptr, flags));
  const rice::BatchParams d;
  g_object_class_install_property(
      gobject_class, PROP_MASS_MODEL,
      g_param_spec_enum("mass-model", "Mass model", "Which lines of eq. 4.12 turn area (mm^2) into mass (mg)",
                        GST_TYPE_RICE_MASS_MODEL, (gint)d.mass_model.kind, flags));
  struct MassProp {
    guint id;
    const char* name;
    const char* nick;
    const char* blurb;
    double value;
  };
  const MassProp mass_props[] = {
      {PROP_MASS_A, "mass-a", "Mass slope (mg/mm^2)", "Slope a of M = aA + b with mass-model=both", d.mass_model.both.a},
      {PROP_MASS_B, "mass-b", "Mass intercept (mg)", "Intercept b of M = aA + b with mass-model=both",
       d.mass_model.both.b},
      {PROP_MASS_A_BROKEN, "mass-a-broken", "Broken mass slope (mg/mm^2)",
       "Slope a for broken kernels with mass-model=by-class", d.mass_model.broken.a},
      {PROP_MASS_B_BROKEN, "mass-b-broken", "Broken mass intercept (mg)",
       "Intercept b for broken kernels with mass-model=by-class",
       d.mass_model.broken.b},
      {PROP_MASS_A_HEAD, "mass-a-head", "Head mass slope (mg/mm^2)",
       "Slope a for head kernels with mass-model=by-class", d.mass_model.head.a},
      {PROP_MASS_B_HEAD, "mass-b-head", "Head mass intercept (mg)",
       "Intercept b for head kernels with mass-model=by-class", d.mass_model.head.b},
  };
  for (const MassProp& m : mass_props)
    g_object_class_install_property(gobject_class, m.id,
                                    g_param_spec_double(m.name, m.nick, m.blurb, -1000.0, 1000.0, m.value, flags));
  g_object_class_install_property(
      gobject_class, PROP_MASS_MODEL_FILE,
      g_param_spec_string("mass-model-file", "Mass model file",
                          "YAML mass model from rice-mass-fit; unset: the mass-* properties",
                          nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_BIAS_CORRECTION,
      g_param_spec_enum("bias-correction", "Visibility-bias correction",
                        "Correction of the visibility bias towards short kernels (thesis §4.4)",
                        GST_TYPE_RICE_BIAS_CORRECTION, (gint)d.bias_correction, flags));
  g_object_class_install_property(
      gobject_class, PROP_VISIBILITY_MODEL_FILE,
      g_param_spec_string("visibility-model-file", "Visibility model file",
                          "YAML p(v|l) model (from rice-visibility), needed by bias-correction=bayes", nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_BAND_EDGES,
      g_param_spec_string("band-edges", "Length band edges",
                          "Comma-separated increasing fractions of the whole-kernel length that bound the bands",
                          "0.25,0.5,0.75", flags));
  g_object_class_install_property(
      gobject_class, PROP_HISTOGRAM_BIN_MM,
      g_param_spec_double("histogram-bin-mm", "Histogram bin (mm)",
                          "Bin width of the length histogram in each batch line, 0 to 12 mm", 0.01, 6.0,
                          d.histogram_bin_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_ROLLING_BATCHES,
      g_param_spec_uint("rolling-batches", "Rolling batches",
                        "Batches the rolling figure pools, this one included; 0: off", 0,
                        100000, (guint)d.rolling_batches, flags));
  g_object_class_install_property(
      gobject_class, PROP_TARGET_CI95,
      g_param_spec_double("target-ci95", "Target 95 % half-width (points)",
                          "95 % half-width of broken % a batch should reach, in points; fewer kernels: a warning",
                          0.01, 100.0, d.target_half_width_pct, flags));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice batch statistics", "Filter/Analyzer/Video",
                                        "Reports broken % by count per batch of kernels, as JSON lines and bus "
                                        "messages (thesis §4.1)",
                                        "rice-broken project");
  trans_class->start = gst_rice_batch_start;
  trans_class->stop = gst_rice_batch_stop;
  trans_class->sink_event = gst_rice_batch_sink_event;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_batch_process;
  GST_DEBUG_CATEGORY_INIT(rice_batch_debug, "ricebatch", 0, "rice batch statistics");
}

static void gst_rice_batch_init(GstRiceBatch* self) {
  rice_members_construct(&self->settings, &self->state);
}
