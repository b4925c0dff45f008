/**
 * SECTION:element-riceclassify
 * @title: riceclassify
 *
 * Classifies each measured kernel as head or broken.
 *
 * - method=length (default): the length rule of thesis §4.1, broken when its
 *   length is below tau (broken-threshold-mm if set, else three quarters of
 *   head-length-mm); p_broken is 1 or 0.
 * - method=shape: the K-NN shape posterior of chapter 5 (CCDC, VEL, CH
 *   features of the calibrated contour, one K-NN estimator per feature,
 *   combined by eq. 2.37) from model-file; p_broken is the posterior of the
 *   broken class and the kernel is broken when it exceeds 1/2.
 * - method=cascade: as the thesis recommends (chapter 5, Fig. 5.1), the
 *   clear cases go by length, the marginal ones by shape: shape decides from
 *   margin-below-mm under tau (2 mm, where a blend's shorter variety has its
 *   whole kernels) to margin-mm over it.
 *
 * Model files are written by rice-train (from labelled kernel thumbnails or a
 * feature CSV). A missing, corrupt or wrong-version model is an element error
 * when the element starts.
 *
 * ## Example launch lines
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify head-length-mm=6.6 ! ricebatch report-location=/dev/stdout ! fakesink
 * gst-launch-1.0 ricesimsrc num-buffers=100 ! ricesegment ! ricesingles ! ricelength ! riceclassify method=cascade model-file=shape.yml.gz margin-mm=0.5 ! ricebatch report-location=/dev/stdout ! fakesink
 * ]|
 */
#include "gstriceclassify.h"

#include <cmath>
#include <memory>
#include <string>

#include "classify/cascade_rule.h"
#include "classify/length_rule.h"
#include "classify/shape_model_file.h"
#include "common/rice-enum.h"
#include "common/rice-settings.h"
#include "common/rice-stage.h"
#include "meta/rice-frame-meta-impl.h"
#include "stats/head_length_estimator.h"
#include "shape/signature_start.h"

GST_DEBUG_CATEGORY_STATIC(rice_classify_debug);
#define GST_CAT_DEFAULT rice_classify_debug

enum {
  PROP_0,
  PROP_HEAD_LENGTH_MM,
  PROP_BROKEN_THRESHOLD_MM,
  PROP_METHOD,
  PROP_MODEL_FILE,
  PROP_ESTIMATOR,
  PROP_K,
  PROP_MARGIN_MM,
  PROP_MARGIN_BELOW_MM,
  PROP_HEAD_LENGTH_AUTO
};

#define DEFAULT_METHOD rice::ClassifyMethod::length
#define DEFAULT_ESTIMATOR rice::KnnEstimator::prop  // §5.2 Exp. 5.5: PROP did best on 6,000 kernels (Table 5.4)
#define DEFAULT_K 0                                 // the model's own K

#define GST_TYPE_RICE_CLASSIFY_METHOD (gst_rice_classify_method_get_type())
#define GST_TYPE_RICE_KNN_ESTIMATOR (gst_rice_knn_estimator_get_type())

/* Values are those of rice::ClassifyMethod. */
static GType gst_rice_classify_method_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {(gint)rice::ClassifyMethod::length, "Length rule: broken below tau (thesis §4.1)", "length"},
        {(gint)rice::ClassifyMethod::shape, "Shape posterior of the K-NN model (thesis chapter 5)", "shape"},
        {(gint)rice::ClassifyMethod::cascade,
         "Length outside tau +- margin-mm, shape within it (thesis chapter 5, Fig. 5.1)", "cascade"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceClassifyMethod", values));
  }
  return type;
}

/* Values are those of rice::KnnEstimator. */
static GType gst_rice_knn_estimator_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    g_once_init_leave(&type, rice_enum_register("GstRiceKnnEstimator", rice::all_knn_estimators(),
                                                rice::nick, rice::to_string, rice::summary));
  }
  return type;
}

// Copied once per frame (method, model-file, estimator and k change only in READY: the model is loaded in start()).
struct RiceClassifySettings {
  rice::CascadeParams cascade;
  rice::ClassifyMethod method = DEFAULT_METHOD;
  std::string model_file;
  rice::KnnEstimator estimator = DEFAULT_ESTIMATOR;
  int k = DEFAULT_K;
  bool head_length_auto = false;
};

struct RiceClassifyState {
  std::shared_ptr<const rice::ShapeModel> model;  // method=shape|cascade: loaded in start()
  rice::HeadLengthEstimator head_length;          // the whole-kernel length seen so far
};

struct _GstRiceClassify {
  GstRiceStage parent;
  RiceClassifySettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<RiceClassifyState> state;  // from start() to stop()
};

G_DEFINE_TYPE(GstRiceClassify, gst_rice_classify, GST_TYPE_RICE_STAGE);
GST_ELEMENT_REGISTER_DEFINE(riceclassify, "riceclassify", GST_RANK_NONE, GST_TYPE_RICE_CLASSIFY);

static void gst_rice_classify_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(object);
  GST_OBJECT_LOCK(self);
  RiceClassifySettings& s = self->settings;
  switch (prop_id) {
    case PROP_HEAD_LENGTH_MM: s.cascade.length.head_length_mm = g_value_get_double(value); break;
    case PROP_BROKEN_THRESHOLD_MM: s.cascade.length.broken_threshold_mm = g_value_get_double(value); break;
    case PROP_METHOD: s.method = (rice::ClassifyMethod)g_value_get_enum(value); break;
    case PROP_MODEL_FILE: s.model_file = g_value_get_string(value) ? g_value_get_string(value) : ""; break;
    case PROP_ESTIMATOR: s.estimator = (rice::KnnEstimator)g_value_get_enum(value); break;
    case PROP_K: s.k = (int)g_value_get_uint(value); break;
    case PROP_MARGIN_MM: s.cascade.margin_mm = g_value_get_double(value); break;
    case PROP_MARGIN_BELOW_MM: s.cascade.margin_below_mm = g_value_get_double(value); break;
    case PROP_HEAD_LENGTH_AUTO: s.head_length_auto = g_value_get_boolean(value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_classify_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(object);
  GST_OBJECT_LOCK(self);
  const RiceClassifySettings& s = self->settings;
  switch (prop_id) {
    case PROP_HEAD_LENGTH_MM: g_value_set_double(value, s.cascade.length.head_length_mm); break;
    case PROP_BROKEN_THRESHOLD_MM: g_value_set_double(value, s.cascade.length.broken_threshold_mm); break;
    case PROP_METHOD: g_value_set_enum(value, (gint)s.method); break;
    case PROP_MODEL_FILE: g_value_set_string(value, s.model_file.empty() ? nullptr : s.model_file.c_str()); break;
    case PROP_ESTIMATOR: g_value_set_enum(value, (gint)s.estimator); break;
    case PROP_K: g_value_set_uint(value, (guint)s.k); break;
    case PROP_MARGIN_MM: g_value_set_double(value, s.cascade.margin_mm); break;
    case PROP_MARGIN_BELOW_MM: g_value_set_double(value, s.cascade.margin_below_mm); break;
    case PROP_HEAD_LENGTH_AUTO: g_value_set_boolean(value, s.head_length_auto); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

/* Loads the model when the method needs one; an element error otherwise. */
static gboolean gst_rice_classify_start(GstBaseTransform* trans) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(trans);
  // A new stream: the whole-kernel length is learnt again.
  self->state = std::make_unique<RiceClassifyState>();
  const RiceClassifySettings s = rice_settings_copy(self, self->settings);
  if (s.method == rice::ClassifyMethod::length) return TRUE;
  if (s.model_file.empty()) {
    GST_ELEMENT_ERROR(self, RESOURCE, NOT_FOUND,
                      ("method=%s needs a shape model: set model-file (rice-train writes one)",
                       s.method == rice::ClassifyMethod::shape ? "shape" : "cascade"),
                      (nullptr));
    return FALSE;
  }
  try {
    auto model = std::make_shared<const rice::ShapeModel>(rice::load_shape_model(s.model_file));
    const bool tabulated = s.estimator != rice::KnnEstimator::prop && s.estimator != rice::KnnEstimator::wprop;
    if (tabulated && s.k != 0 && s.k != model->k())
      throw std::runtime_error(std::string(rice::to_string(s.estimator)) + " was tabulated for K = " +
                               std::to_string(model->k()) + " in '" + s.model_file + "'; set k=0 or k=" +
                               std::to_string(model->k()) + ", or retrain with --k " + std::to_string(s.k));
    if (s.k > 0 && static_cast<size_t>(s.k) > model->spaces.front().training().size())
      throw std::runtime_error("k=" + std::to_string(s.k) + " exceeds the " +
                               std::to_string(model->spaces.front().training().size()) + " training kernels of '" +
                               s.model_file + "'");
    GST_INFO_OBJECT(self, "loaded shape model '%s': %zu features, %zu training kernels, K = %d", s.model_file.c_str(),
                    model->features.size(), model->spaces.front().training().size(), model->k());
    self->state->model = model;
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, READ, ("Cannot use the shape model: %s", e.what()), (nullptr));
    return FALSE;
  }
  return TRUE;
}

static gboolean gst_rice_classify_stop(GstBaseTransform* trans) {
  GST_RICE_CLASSIFY(trans)->state.reset();
  return TRUE;
}

static RiceGrainClass to_rice_class(rice::GrainClass c) {
  return c == rice::GrainClass::broken ? RICE_GRAIN_CLASS_BROKEN
         : c == rice::GrainClass::head ? RICE_GRAIN_CLASS_HEAD
                                       : RICE_GRAIN_CLASS_UNKNOWN;
}

static GstFlowReturn gst_rice_classify_process(GstRiceStage* stage, GstBuffer* buffer) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(stage);
  RiceFrame* frame = gst_rice_stage_require_frame(stage, buffer);
  if (!frame) return GST_FLOW_ERROR;
  if (!(frame->stages & RICE_STAGE_LENGTH)) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT, ("riceclassify needs measured kernels: put ricelength upstream of it"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  RiceClassifySettings s = rice_settings_copy(self, self->settings);
  RiceClassifyState& st = *self->state;
  const std::shared_ptr<const rice::ShapeModel>& model = st.model;
  bool settled = true;
  if (s.head_length_auto) {
    // The estimate from the kernels before this frame; head-length-mm, provisionally, until there are enough.
    const double estimate = st.head_length.estimate();
    settled = std::isfinite(estimate);
    if (settled) s.cascade.length.head_length_mm = estimate;
    for (guint i = 0; i < frame->n_objects; ++i)
      if (frame->objects[i].status == RICE_OBJECT_STATUS_SINGLE) st.head_length.add(frame->objects[i].length_mm);
  }
  // While the head length settles, the cascade decides by length alone: its margin is around a tau not known
  // yet, and ricebatch re-decides length-rule classes once it is (frame->classes_by_length).
  const bool length_only = s.method == rice::ClassifyMethod::length ||
                           (s.method == rice::ClassifyMethod::cascade && !settled);
  if (length_only) s.method = rice::ClassifyMethod::length;
  if (s.method != rice::ClassifyMethod::length && !model) {
    GST_ELEMENT_ERROR(self, CORE, STATE_CHANGE, ("method changed to shape or cascade after start: no model loaded"),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  const rice::Calibration& calibration = gst_rice_stage_frame_calibration(stage, buffer);

  try {
    for (guint i = 0; i < frame->n_objects; ++i) {
      RiceObject* o = &frame->objects[i];
      if (o->status != RICE_OBJECT_STATUS_SINGLE) continue;
      if (!rice::needs_shape(s.method, o->length_mm, s.cascade)) {
        const rice::GrainClass c = rice::classify_by_length(o->length_mm, s.cascade.length);
        o->grain_class = to_rice_class(c);
        // The length rule is certain of its own decision.
        o->p_broken = c == rice::GrainClass::unknown ? o->p_broken : (c == rice::GrainClass::broken ? 1.0 : 0.0);
        continue;
      }
      if (o->contour_length == 0) continue;
      const std::vector<cv::Point2d> contour_mm = rice::contour_in_mm(rice_frame_object_contour(frame, o), calibration);
      const rice::Posterior p = rice::shape_posterior(*model, contour_mm, s.estimator, s.k);
      o->p_broken = p[static_cast<size_t>(model->broken_class)];
      o->grain_class = to_rice_class(rice::classify_by_posterior(o->p_broken));
      GST_TRACE_OBJECT(self, "object %u: %.3f mm, shape p_broken %.4f", o->id, o->length_mm, o->p_broken);
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, FAILED, ("Shape classification failed: %s", e.what()), (nullptr));
    return GST_FLOW_ERROR;
  }
  frame->threshold_mm = s.cascade.length.threshold_mm();
  frame->head_length_mm = s.cascade.length.head_length_mm;
  frame->head_length_settled = settled ? 1 : 0;
  frame->classes_by_length = length_only ? 1 : 0;
  frame->stages |= RICE_STAGE_CLASSIFY;
  rice_buffer_sync_roi_metas(buffer, frame);
  return GST_FLOW_OK;
}

static void gst_rice_classify_finalize(GObject* object) {
  GstRiceClassify* self = GST_RICE_CLASSIFY(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_classify_parent_class)->finalize(object);
}

static void gst_rice_classify_class_init(GstRiceClassifyClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->set_property = gst_rice_classify_set_property;
  gobject_class->get_property = gst_rice_classify_get_property;
  gobject_class->finalize = gst_rice_classify_finalize;
  const rice::CascadeParams d;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  const auto ready_flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  g_object_class_install_property(
      gobject_class, PROP_HEAD_LENGTH_MM,
      g_param_spec_double("head-length-mm", "Head-kernel length (mm)",
                          "Mean length of a whole kernel of the variety; tau is three quarters of it",
                          0.1, 100.0, d.length.head_length_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_BROKEN_THRESHOLD_MM,
      g_param_spec_double("broken-threshold-mm", "Broken threshold tau (mm)",
                          "Kernels shorter than this are broken; 0: 0.75 x head-length-mm", 0.0,
                          100.0, d.length.broken_threshold_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_METHOD,
      g_param_spec_enum("method", "Classification method",
                        "Classification method: length rule, K-NN shape posterior, or a cascade of both",
                        GST_TYPE_RICE_CLASSIFY_METHOD, (gint)DEFAULT_METHOD, ready_flags));
  g_object_class_install_property(
      gobject_class, PROP_MODEL_FILE,
      g_param_spec_string("model-file", "Shape model file",
                          "Shape model written by rice-train, read at start by method=shape or cascade",
                          nullptr, ready_flags));
  g_object_class_install_property(
      gobject_class, PROP_ESTIMATOR,
      g_param_spec_enum("estimator", "K-NN posterior estimator",
                        "Posterior estimator of each feature's K-NN system (thesis §2.6.3, §5.1)",
                        GST_TYPE_RICE_KNN_ESTIMATOR, (gint)DEFAULT_ESTIMATOR, ready_flags));
  g_object_class_install_property(
      gobject_class, PROP_K,
      g_param_spec_uint("k", "Neighbours K",
                        "Nearest neighbours per query; 0: the model's K",
                        0, 1000, DEFAULT_K, ready_flags));
  g_object_class_install_property(
      gobject_class, PROP_MARGIN_MM,
      g_param_spec_double("margin-mm", "Cascade margin (mm)",
                          "method=cascade: shape decides up to this many mm above tau (below: margin-below-mm)",
                          0.0, 100.0, d.margin_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_MARGIN_BELOW_MM,
      g_param_spec_double("margin-below-mm", "Cascade margin below tau (mm)",
                          "method=cascade: shape decides down to this many mm below tau; 0: margin-mm",
                          0.0, 100.0, d.margin_below_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_HEAD_LENGTH_AUTO,
      g_param_spec_boolean("head-length-auto", "Whole-kernel length from the stream",
                           "Learn the whole-kernel length, and with it tau, from the kernels seen so far",
                           FALSE, flags));
  gst_element_class_set_static_metadata(GST_ELEMENT_CLASS(klass), "Rice kernel classification",
                                        "Filter/Analyzer/Video",
                                        "Classifies measured kernels as head or broken by the length rule (thesis "
                                        "§4.1), a K-NN shape posterior (chapter 5) or a cascade of both",
                                        "rice-broken project");
  GST_BASE_TRANSFORM_CLASS(klass)->start = gst_rice_classify_start;
  GST_BASE_TRANSFORM_CLASS(klass)->stop = gst_rice_classify_stop;
  GST_RICE_STAGE_CLASS(klass)->process = gst_rice_classify_process;
  GST_DEBUG_CATEGORY_INIT(rice_classify_debug, "riceclassify", 0, "rice kernel classification");
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_CLASSIFY_METHOD, (GstPluginAPIFlags)0);
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_KNN_ESTIMATOR, (GstPluginAPIFlags)0);
}

static void gst_rice_classify_init(GstRiceClassify* self) {
  rice_members_construct(&self->settings, &self->state);
}
