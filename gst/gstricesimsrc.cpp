/**
 * SECTION:element-ricesimsrc
 * @title: ricesimsrc
 *
 * A simulated chute: GRAY8 frames of a sparse flow of rice kernels on a dark
 * background as the dark-field strobe set-up sees them (head and broken
 * kernels, touching kernels, kernels cut by the frame, brighter rims, uneven
 * illumination, dust, sensor noise, anti-aliased edges). Deterministic per
 * seed. Each buffer carries the simulator's ground truth as a custom meta
 * "RiceSimTruthMeta" (structure "rice-sim-truth": singles, broken-singles and
 * a list of "rice-sim-kernel" structures), which ricebatch reports beside its
 * measurements.
 *
 * lens= sees the chute through a camera model with Brown distortion and a
 * tilted plane (presets none, 8mm, 16mm; lens-overrides for any value), and
 * scene=target shows the dot-grid calibration target instead of rice, so that
 * ricecalib can be tested against a known lens (docs/calibration.md).
 *
 * kernels=DIR composes the frames from real photographed kernels
 * (lib/sim/real_kernel_scene.h, docs/real-kernels.md), blended by variety
 * (blend=), at kernels-pixels-per-mm; the truth's kernel structures add
 * variety and parent-length-mm.
 *
 * fault= plays a fault of the rig from fault-start-frame up to
 * fault-end-frame (glass-dirt, defocus, dim-light, dense-feed, stopped-feed,
 * dropped-frames; lib/sim/rig_fault.h), for ricehealth's checks
 * (docs/health.md).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc num-buffers=600 fault=defocus fault-start-frame=300 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricehealth ! fakesink
 * gst-launch-1.0 ricesimsrc num-buffers=200 broken-fraction=0.25 seed=7 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=2000 report-location=/dev/stdout ! fakesink
 * gst-launch-1.0 ricesimsrc kernels=tests/data/koklu blend=Basmati:0.8,Karacadag:0.2 num-buffers=100 ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains=1000 report-location=/dev/stdout ! fakesink
 * gst-launch-1.0 ricesimsrc scene=target lens=8mm num-buffers=1 ! ricecalib mode=calibrate calibration-file=chute.yaml ! fakesink
 * ]|
 */
#include "gstricesimsrc.h"

#include <gst/video/video.h>

#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "common/rice-settings.h"
#include "common/rice-sim-truth.h"
#include "meta/rice-frame-meta-impl.h"
#include "sim/chute_sim.h"
#include "sim/kernel_photos.h"
#include "sim/real_kernel_scene.h"
#include "sim/rig_fault.h"
#include "sim/target_render.h"

GST_DEBUG_CATEGORY_STATIC(rice_sim_src_debug);
#define GST_CAT_DEFAULT rice_sim_src_debug

enum {
  PROP_0, PROP_SEED, PROP_BROKEN_FRACTION, PROP_COVERAGE, PROP_PIXELS_PER_MM, PROP_WIDTH, PROP_HEIGHT,
  PROP_FRAMERATE, PROP_ILLUMINATION_GRADIENT, PROP_DUST, PROP_NOISE, PROP_HEAD_LENGTH_MM, PROP_IS_LIVE,
  PROP_MASS_SCATTER, PROP_TUMBLING, PROP_SCENE, PROP_LENS, PROP_LENS_OVERRIDES, PROP_TARGET_ROTATION_DEG,
  PROP_KERNELS, PROP_KERNELS_PIXELS_PER_MM, PROP_BLEND, PROP_KERNELS_OVERLAP, PROP_FAULT, PROP_FAULT_START_FRAME, PROP_FAULT_END_FRAME
};

#define GST_TYPE_RICE_SIM_FAULT (gst_rice_sim_fault_get_type())
static GType gst_rice_sim_fault_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    using rice::sim::RigFault;
    static const GEnumValue values[] = {
        {(gint)RigFault::none, "A healthy rig", "none"},
        {(gint)RigFault::glass_dirt, "Three 0.8 mm spots of dirt stuck on the glass", "glass-dirt"},
        {(gint)RigFault::defocus, "The lens out of focus: a Gaussian blur of 1.5 px", "defocus"},
        {(gint)RigFault::dim_light, "The strobe at 70 % of its light", "dim-light"},
        {(gint)RigFault::dense_feed, "Eight times the kernels (5 % coverage becomes about 34 %)", "dense-feed"},
        {(gint)RigFault::stopped_feed, "No kernels", "stopped-feed"},
        {(gint)RigFault::dropped_frames, "The camera loses every 4th frame (counter and timestamps skip)",
         "dropped-frames"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceSimFault", values));
  }
  return type;
}

typedef enum { RICE_SIM_SCENE_RICE = 0, RICE_SIM_SCENE_TARGET = 1 } RiceSimScene;

#define GST_TYPE_RICE_SIM_SCENE (gst_rice_sim_scene_get_type())
static GType gst_rice_sim_scene_get_type(void) {
  static GType type = 0;
  if (g_once_init_enter(&type)) {
    static const GEnumValue values[] = {
        {RICE_SIM_SCENE_RICE, "A flow of rice kernels (with truth meta)", "rice"},
        {RICE_SIM_SCENE_TARGET, "The dot-grid calibration target of thesis §3.1.1 (1 mm dots, 2 mm pitch), static",
         "target"},
        {0, nullptr, nullptr},
    };
    g_once_init_leave(&type, g_enum_register_static("GstRiceSimScene", values));
  }
  return type;
}

constexpr guint64 kDefaultSeed = 1;
// Relative scatter of true kernel masses about the mass line: with masses of
// 3 to 20 mg this gives an r^2 near Table 4.10's 0.92-0.93.
constexpr double kDefaultMassScatter = 0.08;

// Copied once in start(); fault, mass-scatter and framerate also once per frame.
struct SimSrcSettings {
  rice::sim::SimParams params;
  guint64 seed = kDefaultSeed;
  gint fps_n = 20, fps_d = 1;
  gdouble mass_scatter = kDefaultMassScatter;
  gint scene = RICE_SIM_SCENE_RICE;
  std::optional<std::string> lens = std::string("none");  // lens preset name (lib/sim/lens_model.h); unset: none
  std::shared_ptr<const GstStructure> lens_overrides;    // optional fields replacing the preset's values
  gdouble target_rotation_deg = 0.0;
  std::string kernels;  // folder of real kernel photos (lib/sim/kernel_photos.h); empty: synthetic kernels
  gdouble kernels_pixels_per_mm = rice::sim::RealSceneParams().kernels_pixels_per_mm;  // their scale
  gboolean kernels_overlap = !rice::sim::RealSceneParams().monolayer;  // RealSceneParams::monolayer off
  std::string blend;    // variety shares, "Basmati:0.5,Karacadag:0.5"
  rice::sim::RigFaultParams fault;  // the rig fault played (lib/sim/rig_fault.h)
};

struct SimSrcState {
  std::optional<cv::Mat> target_image;  // scene=target: the rendered target, sent every frame
  std::unique_ptr<rice::sim::ChuteSimulator> simulator;
  std::unique_ptr<rice::sim::RealKernelScene> real_scene;  // kernels=: used instead of simulator
  std::mt19937_64 mass_rng;  // true kernel masses, seeded from seed
  guint64 n_frames = 0;
};

struct _GstRiceSimSrc {
  GstPushSrc parent;
  SimSrcSettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<SimSrcState> state;  // from start() to stop()
  GstVideoInfo info;                   // negotiated in set_caps()
};

G_DEFINE_TYPE(GstRiceSimSrc, gst_rice_sim_src, GST_TYPE_PUSH_SRC);
GST_ELEMENT_REGISTER_DEFINE(ricesimsrc, "ricesimsrc", GST_RANK_NONE, GST_TYPE_RICE_SIM_SRC);

static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE(
    "src", GST_PAD_SRC, GST_PAD_ALWAYS,
    GST_STATIC_CAPS("video/x-raw, format = (string) GRAY8, width = (int) [ 16, 8192 ], height = (int) [ 16, 8192 ], "
                    "framerate = (fraction) [ 1/1000, 1000/1 ]"));

static void gst_rice_sim_src_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(object);
  GST_OBJECT_LOCK(self);
  SimSrcSettings& st = self->settings;
  rice::sim::SimParams& p = st.params;
  switch (prop_id) {
    case PROP_SEED: st.seed = g_value_get_uint64(value); break;
    case PROP_BROKEN_FRACTION: p.broken_fraction = g_value_get_double(value); break;
    case PROP_COVERAGE: p.coverage = g_value_get_double(value); break;
    case PROP_PIXELS_PER_MM: p.pixels_per_mm = g_value_get_double(value); break;
    case PROP_WIDTH: p.width = g_value_get_int(value); break;
    case PROP_HEIGHT: p.height = g_value_get_int(value); break;
    case PROP_FRAMERATE:
      st.fps_n = gst_value_get_fraction_numerator(value);
      st.fps_d = gst_value_get_fraction_denominator(value);
      break;
    case PROP_ILLUMINATION_GRADIENT: p.illumination_gradient = g_value_get_double(value); break;
    case PROP_DUST: p.dust = g_value_get_double(value); break;
    case PROP_NOISE: p.noise = g_value_get_double(value); break;
    case PROP_HEAD_LENGTH_MM: p.head_length_mm = g_value_get_double(value); break;
    case PROP_MASS_SCATTER: st.mass_scatter = g_value_get_double(value); break;
    case PROP_TUMBLING: p.tumbling_fraction = g_value_get_double(value); break;
    case PROP_SCENE: st.scene = g_value_get_enum(value); break;
    case PROP_LENS:
      if (g_value_get_string(value))
        st.lens = g_value_get_string(value);
      else
        st.lens.reset();
      break;
    case PROP_LENS_OVERRIDES: {
      const GstStructure* o = gst_value_get_structure(value);
      st.lens_overrides.reset(o ? gst_structure_copy(o) : nullptr, [](const GstStructure* g) {
        if (g) gst_structure_free(const_cast<GstStructure*>(g));
      });
      break;
    }
    case PROP_TARGET_ROTATION_DEG: st.target_rotation_deg = g_value_get_double(value); break;
    case PROP_KERNELS: st.kernels = g_value_get_string(value) ? g_value_get_string(value) : ""; break;
    case PROP_KERNELS_PIXELS_PER_MM: st.kernels_pixels_per_mm = g_value_get_double(value); break;
    case PROP_BLEND: st.blend = g_value_get_string(value) ? g_value_get_string(value) : ""; break;
    case PROP_KERNELS_OVERLAP: st.kernels_overlap = g_value_get_boolean(value); break;
    case PROP_FAULT: st.fault.fault = (rice::sim::RigFault)g_value_get_enum(value); break;
    case PROP_FAULT_START_FRAME: st.fault.start_frame = g_value_get_uint64(value); break;
    case PROP_FAULT_END_FRAME: st.fault.end_frame = g_value_get_uint64(value); break;
    case PROP_IS_LIVE:
      GST_OBJECT_UNLOCK(self);
      gst_base_src_set_live(GST_BASE_SRC(self), g_value_get_boolean(value));
      return;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_sim_src_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(object);
  GST_OBJECT_LOCK(self);
  const SimSrcSettings& st = self->settings;
  const rice::sim::SimParams& p = st.params;
  switch (prop_id) {
    case PROP_SEED: g_value_set_uint64(value, st.seed); break;
    case PROP_BROKEN_FRACTION: g_value_set_double(value, p.broken_fraction); break;
    case PROP_COVERAGE: g_value_set_double(value, p.coverage); break;
    case PROP_PIXELS_PER_MM: g_value_set_double(value, p.pixels_per_mm); break;
    case PROP_WIDTH: g_value_set_int(value, p.width); break;
    case PROP_HEIGHT: g_value_set_int(value, p.height); break;
    case PROP_FRAMERATE: gst_value_set_fraction(value, st.fps_n, st.fps_d); break;
    case PROP_ILLUMINATION_GRADIENT: g_value_set_double(value, p.illumination_gradient); break;
    case PROP_DUST: g_value_set_double(value, p.dust); break;
    case PROP_NOISE: g_value_set_double(value, p.noise); break;
    case PROP_HEAD_LENGTH_MM: g_value_set_double(value, p.head_length_mm); break;
    case PROP_MASS_SCATTER: g_value_set_double(value, st.mass_scatter); break;
    case PROP_TUMBLING: g_value_set_double(value, p.tumbling_fraction); break;
    case PROP_SCENE: g_value_set_enum(value, st.scene); break;
    case PROP_LENS: g_value_set_string(value, st.lens ? st.lens->c_str() : nullptr); break;
    case PROP_LENS_OVERRIDES: gst_value_set_structure(value, st.lens_overrides.get()); break;
    case PROP_TARGET_ROTATION_DEG: g_value_set_double(value, st.target_rotation_deg); break;
    case PROP_KERNELS: g_value_set_string(value, st.kernels.empty() ? nullptr : st.kernels.c_str()); break;
    case PROP_KERNELS_PIXELS_PER_MM: g_value_set_double(value, st.kernels_pixels_per_mm); break;
    case PROP_BLEND: g_value_set_string(value, st.blend.empty() ? nullptr : st.blend.c_str()); break;
    case PROP_KERNELS_OVERLAP: g_value_set_boolean(value, st.kernels_overlap); break;
    case PROP_FAULT: g_value_set_enum(value, (gint)st.fault.fault); break;
    case PROP_FAULT_START_FRAME: g_value_set_uint64(value, st.fault.start_frame); break;
    case PROP_FAULT_END_FRAME: g_value_set_uint64(value, st.fault.end_frame); break;
    case PROP_IS_LIVE:
      GST_OBJECT_UNLOCK(self);
      g_value_set_boolean(value, gst_base_src_is_live(GST_BASE_SRC(self)));
      return;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec); break;
  }
  GST_OBJECT_UNLOCK(self);
}

static GstCaps* gst_rice_sim_src_get_caps(GstBaseSrc* src, GstCaps* filter) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(src);
  GST_OBJECT_LOCK(self);
  const SimSrcSettings& st = self->settings;
  GstCaps* caps = gst_caps_new_simple("video/x-raw", "format", G_TYPE_STRING, "GRAY8", "width", G_TYPE_INT,
                                      st.params.width, "height", G_TYPE_INT, st.params.height, "framerate",
                                      GST_TYPE_FRACTION, st.fps_n, st.fps_d, nullptr);
  GST_OBJECT_UNLOCK(self);
  if (filter) {
    GstCaps* both = gst_caps_intersect_full(filter, caps, GST_CAPS_INTERSECT_FIRST);
    gst_caps_unref(caps);
    caps = both;
  }
  return caps;
}

static gboolean gst_rice_sim_src_set_caps(GstBaseSrc* src, GstCaps* caps) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(src);
  if (!gst_video_info_from_caps(&self->info, caps)) return FALSE;
  gst_base_src_set_blocksize(src, (guint)GST_VIDEO_INFO_SIZE(&self->info));
  return TRUE;
}

// The lens preset with the overrides' fields in place of its values. Throws
// std::invalid_argument naming an unknown preset or field.
static rice::sim::LensParams lens_from_settings(const gchar* preset, const GstStructure* overrides,
                                                double pixels_per_mm) {
  rice::sim::LensParams lens = rice::sim::lens_preset(preset ? preset : "none", pixels_per_mm);
  if (!overrides) return lens;
  struct Field {
    const char* name;
    double* value;
  };
  const Field fields[] = {{"focal-px", &lens.focal_px},     {"k1", &lens.k1}, {"k2", &lens.k2},
                          {"k3", &lens.k3},                 {"p1", &lens.p1}, {"p2", &lens.p2},
                          {"tilt-x-deg", &lens.tilt_x_deg}, {"tilt-y-deg", &lens.tilt_y_deg}};
  for (int i = 0; i < gst_structure_n_fields(overrides); ++i) {
    const char* name = gst_structure_nth_field_name(overrides, i);
    bool known = false;
    for (const Field& f : fields) {
      if (std::strcmp(name, f.name) != 0) continue;
      if (!gst_structure_get_double(overrides, name, f.value))
        throw std::invalid_argument(std::string("lens-overrides field ") + name + " must be a double");
      known = true;
    }
    if (!known)
      throw std::invalid_argument(std::string("lens-overrides has an unknown field \"") + name +
                                  "\" (known: focal-px, k1, k2, k3, p1, p2, tilt-x-deg, tilt-y-deg)");
  }
  return lens;
}

static gboolean gst_rice_sim_src_start(GstBaseSrc* src) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(src);
  const SimSrcSettings settings = rice_settings_copy(self, self->settings);
  rice::sim::SimParams params = settings.params;
  const guint64 seed = settings.seed;
  const gint scene = settings.scene;
  const std::string kernels = settings.kernels;
  rice::sim::RealSceneParams scene_params;
  scene_params.kernels_pixels_per_mm = settings.kernels_pixels_per_mm;
  scene_params.blend = settings.blend;
  scene_params.monolayer = !settings.kernels_overlap;
  const rice::sim::RigFaultParams& fault = settings.fault;
  auto st = std::make_unique<SimSrcState>();
  try {
    if (fault.fault != rice::sim::RigFault::none) {
      rice::sim::validate(fault);
      if (scene != RICE_SIM_SCENE_RICE || !kernels.empty())
        throw std::invalid_argument("fault= is played on the synthetic rice scene only (not with scene=target or "
                                    "kernels=)");
    }
    params.lens = lens_from_settings(settings.lens ? settings.lens->c_str() : "none", settings.lens_overrides.get(),
                                     params.pixels_per_mm);
    if (scene == RICE_SIM_SCENE_TARGET) {
      rice::sim::TargetRenderParams t;
      t.width = params.width;
      t.height = params.height;
      t.lens = params.lens;
      t.rotation_deg = settings.target_rotation_deg;
      t.noise = params.noise;
      st->target_image = rice::sim::render_target(t, seed).image;
    }
    st->simulator = std::make_unique<rice::sim::ChuteSimulator>(params, seed);
    if (!kernels.empty() && scene == RICE_SIM_SCENE_RICE) {
      scene_params.frame = params;
      auto photos = std::make_shared<const rice::sim::KernelPhotoSet>(rice::sim::load_kernel_photos(kernels));
      GST_INFO_OBJECT(self, "kernels=%s: %zu kernel photos used, %zu skipped", kernels.c_str(),
                      photos->kernels.size(), photos->skipped.size());
      st->real_scene = std::make_unique<rice::sim::RealKernelScene>(photos, scene_params, seed);
    }
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, LIBRARY, SETTINGS, ("Invalid simulator settings: %s", e.what()), (nullptr));
    return FALSE;
  }
  st->mass_rng.seed(seed ^ 0x6d617373ULL);  // "mass": a stream apart from the images'
  self->state = std::move(st);
  return TRUE;
}

static gboolean gst_rice_sim_src_stop(GstBaseSrc* src) {
  GST_RICE_SIM_SRC(src)->state.reset();
  return TRUE;
}

static void gst_rice_sim_src_get_times(GstBaseSrc* src, GstBuffer* buffer, GstClockTime* start, GstClockTime* end) {
  // Live: basesrc waits for each frame's time on the clock, like a camera.
  if (gst_base_src_is_live(src)) {
    *start = GST_BUFFER_PTS(buffer);
    *end = GST_CLOCK_TIME_IS_VALID(GST_BUFFER_DURATION(buffer)) ? *start + GST_BUFFER_DURATION(buffer)
                                                                : GST_CLOCK_TIME_NONE;
  } else {
    *start = *end = GST_CLOCK_TIME_NONE;
  }
}

// The truth of one frame (lib/sim/frame_truth.h) with the kernels' true
// masses, drawn from the element's own stream of random numbers.
static void attach_truth(SimSrcState& st, double mass_scatter, GstBuffer* buffer, const rice::sim::SimFrame& sim,
                         const std::vector<std::string>* varieties) {
  const std::vector<double> masses = rice::sim::draw_true_masses_mg(sim, mass_scatter, st.mass_rng);
  rice_sim_truth_set(buffer, rice::sim::count_frame_truth(sim, masses, varieties));
}

static GstFlowReturn gst_rice_sim_src_create(GstPushSrc* psrc, GstBuffer** out) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(psrc);
  if (!self->state || GST_VIDEO_INFO_FORMAT(&self->info) == GST_VIDEO_FORMAT_UNKNOWN)
    return GST_FLOW_NOT_NEGOTIATED;
  SimSrcState& st = *self->state;
  GST_OBJECT_LOCK(self);
  const rice::sim::RigFaultParams fault = self->settings.fault;
  const double mass_scatter = self->settings.mass_scatter;
  const gint fps_n = self->settings.fps_n, fps_d = self->settings.fps_d;
  GST_OBJECT_UNLOCK(self);
  rice::sim::SimFrame sim;
  for (;;) {
    if (st.target_image) {
      sim.image = *st.target_image;
    } else if (st.real_scene) {
      sim = st.real_scene->next_frame();
    } else {
      rice::sim::ChuteSimulator& simulator = *st.simulator;
      simulator.set_fault_state(rice::sim::rig_fault_state(fault, st.n_frames,
                                                           cv::Size(simulator.params().width, simulator.params().height),
                                                           simulator.params().pixels_per_mm));
      sim = simulator.next_frame();
    }
    if (!rice::sim::frame_dropped(fault, st.n_frames)) break;
    st.n_frames++;  // lost by the camera: its counter and clock move on
  }
  const int width = GST_VIDEO_INFO_WIDTH(&self->info), height = GST_VIDEO_INFO_HEIGHT(&self->info);
  if (sim.image.cols != width || sim.image.rows != height) {
    GST_ELEMENT_ERROR(self, CORE, NEGOTIATION, ("Simulator frame %dx%d does not match caps %dx%d", sim.image.cols,
                                                sim.image.rows, width, height),
                      (nullptr));
    return GST_FLOW_ERROR;
  }
  GstBuffer* buffer = gst_buffer_new_allocate(nullptr, GST_VIDEO_INFO_SIZE(&self->info), nullptr);
  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &self->info, buffer, GST_MAP_WRITE)) {
    gst_buffer_unref(buffer);
    GST_ELEMENT_ERROR(self, STREAM, FAILED, ("Could not map a new buffer"), (nullptr));
    return GST_FLOW_ERROR;
  }
  guint8* dst = (guint8*)GST_VIDEO_FRAME_PLANE_DATA(&frame, 0);
  const gint stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
  for (int y = 0; y < height; ++y) std::memcpy(dst + (gsize)y * stride, sim.image.ptr(y), (size_t)width);
  gst_video_frame_unmap(&frame);

  GST_BUFFER_PTS(buffer) = gst_util_uint64_scale(st.n_frames, (guint64)fps_d * GST_SECOND, (guint64)fps_n);
  GST_BUFFER_DURATION(buffer) =
      gst_util_uint64_scale(st.n_frames + 1, (guint64)fps_d * GST_SECOND, (guint64)fps_n) - GST_BUFFER_PTS(buffer);
  GST_BUFFER_OFFSET(buffer) = st.n_frames;
  GST_BUFFER_OFFSET_END(buffer) = st.n_frames + 1;
  st.n_frames++;
  if (!st.target_image)
    attach_truth(st, mass_scatter, buffer, sim, st.real_scene ? &st.real_scene->varieties() : nullptr);
  *out = buffer;
  return GST_FLOW_OK;
}

static void gst_rice_sim_src_finalize(GObject* object) {
  GstRiceSimSrc* self = GST_RICE_SIM_SRC(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_sim_src_parent_class)->finalize(object);
}

static void gst_rice_sim_src_class_init(GstRiceSimSrcClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  gobject_class->finalize = gst_rice_sim_src_finalize;
  GstElementClass* element_class = GST_ELEMENT_CLASS(klass);
  GstBaseSrcClass* base_class = GST_BASE_SRC_CLASS(klass);
  gobject_class->set_property = gst_rice_sim_src_set_property;
  gobject_class->get_property = gst_rice_sim_src_get_property;

  const rice::sim::SimParams d;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  g_object_class_install_property(gobject_class, PROP_SEED,
                                  g_param_spec_uint64("seed", "Seed",
                                                      "Random seed; the same seed and settings give the same frames",
                                                      0, G_MAXUINT64, kDefaultSeed, flags));
  g_object_class_install_property(
      gobject_class, PROP_BROKEN_FRACTION,
      g_param_spec_double("broken-fraction", "Broken fraction",
                          "Share of kernels that are broken, by count (0 to 1)",
                          0.0, 1.0, d.broken_fraction, flags));
  g_object_class_install_property(
      gobject_class, PROP_COVERAGE,
      g_param_spec_double("coverage", "Coverage",
                          "Share of the frame area covered by kernels (0 to 0.5)",
                          0.0, 0.5, d.coverage, flags));
  g_object_class_install_property(gobject_class, PROP_PIXELS_PER_MM,
                                  g_param_spec_double("pixels-per-mm", "Pixels per mm",
                                                      "Image scale on the chute plane, pixels per millimetre", 1.0,
                                                      200.0, d.pixels_per_mm, flags));
  g_object_class_install_property(gobject_class, PROP_WIDTH,
                                  g_param_spec_int("width", "Width", "Frame width in pixels", 16, 8192, d.width,
                                                   flags));
  g_object_class_install_property(gobject_class, PROP_HEIGHT,
                                  g_param_spec_int("height", "Height", "Frame height in pixels", 16, 8192, d.height,
                                                   flags));
  g_object_class_install_property(gobject_class, PROP_FRAMERATE,
                                  gst_param_spec_fraction("framerate", "Frame rate", "Frames per second", 1, 1000,
                                                          1000, 1, 20, 1, flags));
  g_object_class_install_property(
      gobject_class, PROP_ILLUMINATION_GRADIENT,
      g_param_spec_double("illumination-gradient", "Illumination gradient",
                          "Relative fall-off of the light from the centre to the corners (0: uniform, 0.9 at most)",
                          0.0, 0.9, d.illumination_gradient, flags));
  g_object_class_install_property(gobject_class, PROP_DUST,
                                  g_param_spec_double("dust", "Dust",
                                                      "Rice-dust specks on the background per 10,000 pixels", 0.0,
                                                      100.0, d.dust, flags));
  g_object_class_install_property(gobject_class, PROP_NOISE,
                                  g_param_spec_double("noise", "Noise",
                                                      "Sensor noise, standard deviation in grey levels", 0.0, 100.0,
                                                      d.noise, flags));
  g_object_class_install_property(
      gobject_class, PROP_HEAD_LENGTH_MM,
      g_param_spec_double("head-length-mm", "Head-kernel length (mm)",
                          "Mean length of a whole kernel (US long grain: 6.6 mm)", 2.0, 20.0, d.head_length_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_MASS_SCATTER,
      g_param_spec_double("mass-scatter", "Mass scatter",
                          "Relative standard deviation of the kernels' true masses about the mass lines",
                          0.0, 0.5, kDefaultMassScatter, flags));
  g_object_class_install_property(
      gobject_class, PROP_TUMBLING,
      g_param_spec_double("tumbling", "Tumbling share",
                          "Share of kernels tilted out of the glass plane and seen foreshortened (0 to 1)",
                          0.0, 1.0, d.tumbling_fraction, flags));
  g_object_class_install_property(
      gobject_class, PROP_SCENE,
      g_param_spec_enum("scene", "Scene",
                        "What the camera sees: the rice flow, or the dot-grid calibration target",
                        GST_TYPE_RICE_SIM_SCENE, RICE_SIM_SCENE_RICE, flags));
  g_object_class_install_property(
      gobject_class, PROP_LENS,
      g_param_spec_string("lens", "Lens",
                          "Camera lens model: none, 8mm or 16mm; pixels-per-mm is the scale at the image centre",
                          "none", flags));
  g_object_class_install_property(
      gobject_class, PROP_LENS_OVERRIDES,
      g_param_spec_boxed("lens-overrides", "Lens overrides",
                         "Values replacing the lens preset's, e.g. \"lens, k1=(double)-0.05\"",
                         GST_TYPE_STRUCTURE, flags));
  g_object_class_install_property(
      gobject_class, PROP_TARGET_ROTATION_DEG,
      g_param_spec_double("target-rotation-deg", "Target rotation (degrees)",
                          "scene=target: rotation of the target's rows from the image x axis", -360.0, 360.0, 0.0,
                          flags));
  g_object_class_install_property(
      gobject_class, PROP_KERNELS,
      g_param_spec_string("kernels", "Kernel photos",
                          "Folder of real single-kernel photos composing the frames; NULL: synthetic kernels",
                          nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_KERNELS_PIXELS_PER_MM,
      g_param_spec_double("kernels-pixels-per-mm", "Kernel photo scale",
                          "kernels=: scale of the photos, photo pixels per mm (Koklu set: 26, docs/real-kernels.md)",
                          0.1, 1000.0, rice::sim::RealSceneParams().kernels_pixels_per_mm, flags));
  g_object_class_install_property(
      gobject_class, PROP_BLEND,
      g_param_spec_string("blend", "Variety blend",
                          "kernels=: variety shares, e.g. \"Basmati:0.5,Karacadag:0.5\"; NULL: all equally",
                          nullptr, flags));
  g_object_class_install_property(
      gobject_class, PROP_KERNELS_OVERLAP,
      g_param_spec_boolean("kernels-overlap", "Kernels drawn over each other",
                           "kernels=: place kernels independently, overlapping where they fall, instead of in one "
                           "touching layer (docs/real-kernels.md)",
                           !rice::sim::RealSceneParams().monolayer, flags));
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_SIM_SCENE, (GstPluginAPIFlags)0);
  g_object_class_install_property(
      gobject_class, PROP_FAULT,
      g_param_spec_enum("fault", "Rig fault",
                        "Rig fault played from fault-start-frame to fault-end-frame (synthetic rice scene only)",
                        GST_TYPE_RICE_SIM_FAULT, (gint)rice::sim::RigFault::none, flags));
  g_object_class_install_property(
      gobject_class, PROP_FAULT_START_FRAME,
      g_param_spec_uint64("fault-start-frame", "Fault start frame",
                          "First frame of the fault, 0-based, dropped frames counted", 0,
                          G_MAXUINT64 - 1, 0, flags));
  g_object_class_install_property(
      gobject_class, PROP_FAULT_END_FRAME,
      g_param_spec_uint64("fault-end-frame", "Fault end frame",
                          "First frame after the fault (the maximum: the fault lasts to the end)", 1, G_MAXUINT64,
                          G_MAXUINT64, flags));
  gst_type_mark_as_plugin_api(GST_TYPE_RICE_SIM_FAULT, (GstPluginAPIFlags)0);
  g_object_class_install_property(
      gobject_class, PROP_IS_LIVE,
      g_param_spec_boolean("is-live", "Is live", "Behave like a camera: produce frames in real time", FALSE,
                           (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY)));

  gst_element_class_set_static_metadata(element_class, "Rice chute simulator", "Source/Video",
                                        "Simulated frames of rice sliding down a glass chute, with ground truth",
                                        "rice-broken project");
  gst_element_class_add_static_pad_template(element_class, &src_template);
  base_class->get_caps = gst_rice_sim_src_get_caps;
  base_class->set_caps = gst_rice_sim_src_set_caps;
  base_class->start = gst_rice_sim_src_start;
  base_class->stop = gst_rice_sim_src_stop;
  base_class->get_times = gst_rice_sim_src_get_times;
  GST_PUSH_SRC_CLASS(klass)->create = gst_rice_sim_src_create;
  GST_DEBUG_CATEGORY_INIT(rice_sim_src_debug, "ricesimsrc", 0, "rice chute simulator");
  rice_sim_truth_meta_register();
}

static void gst_rice_sim_src_init(GstRiceSimSrc* self) {
  rice_members_construct(&self->settings, &self->state);
  gst_video_info_init(&self->info);
  gst_base_src_set_format(GST_BASE_SRC(self), GST_FORMAT_TIME);
  gst_base_src_set_live(GST_BASE_SRC(self), FALSE);
}
