/**
 * SECTION:element-ricepublish
 * @title: ricepublish
 *
 * Publishes the batch lines of ricebatch upstream to an MQTT broker, so that
 * a control-room screen (rice-dashboard) and plant systems see every line of
 * a mill. Pass-through: buffers leave as they came; grey frames of the
 * measuring chain or riceoverlay's colour ones. Topics, under
 * topic-prefix and line (docs/mill.md, "Topics"):
 *
 * - `<prefix>/<line>/batch`: each batch line of docs/reports.md with
 *   "stream_id" (this run's id) and "line" put first; QoS 1. A consumer drops
 *   a batch it already has by (stream_id, batch).
 * - `<prefix>/<line>/health`: the batch line's "health" object, with
 *   stream_id, line and batch first; only when the batch line has one; QoS 1.
 * - `<prefix>/<line>/status`: "online" / "offline", retained; "offline" is
 *   also the last will the broker sends when the connection dies.
 * - `<prefix>/<line>/image`: a JPEG of the frame every snapshot-seconds,
 *   retained (after riceoverlay: the annotated view); QoS 0.
 * - `<prefix>/<line>/kernels`: with kernels=true, one object line per object
 *   of every frame (as ricebatch's grains-location); QoS 0, not spooled.
 *
 * Nothing is lost: batch and health lines go to a spool on disk
 * (spool-location) before they are sent, and leave it only when the broker
 * acknowledged them, in order. While the broker is away the pipeline runs on
 * (it never waits for the network) and the spool grows, up to spool-max-mb,
 * past which the oldest lines are dropped with a warning that says how many.
 * A broker acknowledges a line when it has it, not when it has saved it:
 * killed before its next save, it loses it. So acknowledged lines stay in
 * the spool for resend-seconds (an hour by default, twice Mosquitto's
 * default autosave interval), and every new connection sends them again,
 * in order, before the new ones; consumers drop the duplicates by
 * (stream_id, batch). The spool survives a restart of the pipeline, the
 * window with it: the next run sends what is left first. The client reconnects with a backoff doubling from 0.5 s to
 * 30 s. A broker that refuses the credentials, or a certificate not signed
 * by ca-file, is an element error naming the broker.
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 ricesimsrc ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify !
 * ricebatch ! ricepublish broker=mqtt://127.0.0.1:1883 line=line-1 ! fakesink
 * ]|
 */
#include "gstricepublish.h"

#include <gst/video/video.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

#include "common/rice-batch-line-event.h"
#include "common/rice-element.h"
#include "common/rice-settings.h"
#include "io/broker_address.h"
#include "io/credentials_file.h"
#include "io/json_object_fields.h"
#include "io/json_writer.h"
#include "io/line_spool.h"
#include "io/report_json.h"
#include "io/snapshot_jpeg.h"
#include "io/stream_id.h"
#include "meta/rice-frame-meta-impl.h"
#include "mqtt/spool_publisher.h"

GST_DEBUG_CATEGORY_STATIC(rice_publish_debug);
#define GST_CAT_DEFAULT rice_publish_debug

enum {
  PROP_0,
  PROP_BROKER,
  PROP_TOPIC_PREFIX,
  PROP_LINE,
  PROP_CREDENTIALS_FILE,
  PROP_CA_FILE,
  PROP_CERT_FILE,
  PROP_KEY_FILE,
  PROP_SPOOL_LOCATION,
  PROP_SPOOL_MAX_MB,
  PROP_RESEND_SECONDS,
  PROP_SNAPSHOT_SECONDS,
  PROP_KERNELS
};

#define DEFAULT_BROKER "mqtt://127.0.0.1:1883"
#define DEFAULT_TOPIC_PREFIX "rice"
constexpr double kDefaultSpoolMaxMb = 64.0;      // about 30,000 batch lines of 2 kB: weeks of a mill's batches
constexpr double kDefaultSnapshotSeconds = 5.0;  // a screen's picture, not a video
constexpr int kStopDrainMs = 5000;               // at stop, how long the spool may take to empty
// Acknowledged lines are kept this long (rice::kDefaultResendWindow: twice Mosquitto's default autosave).
constexpr double kDefaultResendSeconds = std::chrono::duration<double>(rice::kDefaultResendWindow).count();

// Copied once, in start(): no property changes while running.
struct PublishSettings {
  std::string broker = DEFAULT_BROKER;
  std::string topic_prefix = DEFAULT_TOPIC_PREFIX;
  std::string line;  // empty: the host's name
  std::string credentials_file, ca_file, cert_file, key_file;
  std::string spool_location;  // empty: default_spool_location(line)
  double spool_max_mb = kDefaultSpoolMaxMb;
  double resend_seconds = kDefaultResendSeconds;
  double snapshot_seconds = kDefaultSnapshotSeconds;
  bool kernels = false;
};

struct PublishState {
  PublishSettings settings;
  std::string stream_id, line, batch_topic, health_topic, image_topic, kernels_topic;
  std::mutex spool_mutex;
  std::unique_ptr<rice::LineSpool> spool;
  std::unique_ptr<rice::SpoolPublisher> publisher;
  gint64 last_snapshot_us = -1;
  bool snapshot_format_warned = false;
  bool window_squeeze_warned = false;
};

struct _GstRicePublish {
  GstBaseTransform parent;
  PublishSettings settings;             // under GST_OBJECT_LOCK
  std::unique_ptr<PublishState> state;  // from start() to stop()
  GstVideoInfo info;                    // negotiated in set_caps()
  gboolean have_info;
};

G_DEFINE_TYPE(GstRicePublish, gst_rice_publish, GST_TYPE_BASE_TRANSFORM);
GST_ELEMENT_REGISTER_DEFINE(ricepublish, "ricepublish", GST_RANK_NONE, GST_TYPE_RICE_PUBLISH);

// The measuring chain's grey formats, and riceoverlay's colour ones: what a snapshot can be made of.
#define RICE_PUBLISH_CAPS GST_VIDEO_CAPS_MAKE("{ GRAY8, GRAY16_LE, BGRx, RGBx, BGRA, RGBA, BGR, RGB }")
static GstStaticPadTemplate sink_template =
    GST_STATIC_PAD_TEMPLATE("sink", GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS(RICE_PUBLISH_CAPS));
static GstStaticPadTemplate src_template =
    GST_STATIC_PAD_TEMPLATE("src", GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS(RICE_PUBLISH_CAPS));

// A topic level the layout can hold: not empty, no MQTT wildcard, no control
// characters, and (for the line's name, one level) no '/'.
static const char* topic_part_problem(const gchar* value, bool one_level) {
  if (!value || !*value) return "it is empty";
  for (const gchar* p = value; *p; ++p) {
    if (*p == '+' || *p == '#') return "MQTT wildcards '+' and '#' cannot be in a topic";
    if ((unsigned char)*p < 0x20) return "control characters cannot be in a topic";
    if (one_level && *p == '/') return "the line's name is one topic level: no '/'";
  }
  return nullptr;
}

static void replace_string(std::string* field, const GValue* value) {
  *field = g_value_get_string(value) ? g_value_get_string(value) : "";
}

static void set_string(GValue* value, const std::string& field) {
  g_value_set_string(value, field.empty() ? nullptr : field.c_str());
}

static void gst_rice_publish_set_property(GObject* object, guint prop_id, const GValue* value, GParamSpec* pspec) {
  GstRicePublish* self = GST_RICE_PUBLISH(object);
  if (prop_id == PROP_TOPIC_PREFIX || prop_id == PROP_LINE) {
    const char* problem = topic_part_problem(g_value_get_string(value), prop_id == PROP_LINE);
    if (problem) {
      RICE_WARN_REFUSED(self, prop_id == PROP_LINE ? "line" : "topic-prefix", "%s", problem);
      return;
    }
  }
  GST_OBJECT_LOCK(self);
  PublishSettings& s = self->settings;
  switch (prop_id) {
    case PROP_BROKER:
      replace_string(&s.broker, value);
      break;
    case PROP_TOPIC_PREFIX:
      replace_string(&s.topic_prefix, value);
      break;
    case PROP_LINE:
      replace_string(&s.line, value);
      break;
    case PROP_CREDENTIALS_FILE:
      replace_string(&s.credentials_file, value);
      break;
    case PROP_CA_FILE:
      replace_string(&s.ca_file, value);
      break;
    case PROP_CERT_FILE:
      replace_string(&s.cert_file, value);
      break;
    case PROP_KEY_FILE:
      replace_string(&s.key_file, value);
      break;
    case PROP_SPOOL_LOCATION:
      replace_string(&s.spool_location, value);
      break;
    case PROP_SPOOL_MAX_MB:
      s.spool_max_mb = g_value_get_double(value);
      break;
    case PROP_RESEND_SECONDS:
      s.resend_seconds = g_value_get_double(value);
      break;
    case PROP_SNAPSHOT_SECONDS:
      s.snapshot_seconds = g_value_get_double(value);
      break;
    case PROP_KERNELS:
      s.kernels = g_value_get_boolean(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_rice_publish_get_property(GObject* object, guint prop_id, GValue* value, GParamSpec* pspec) {
  GstRicePublish* self = GST_RICE_PUBLISH(object);
  GST_OBJECT_LOCK(self);
  const PublishSettings& s = self->settings;
  switch (prop_id) {
    case PROP_BROKER:
      set_string(value, s.broker);
      break;
    case PROP_TOPIC_PREFIX:
      set_string(value, s.topic_prefix);
      break;
    case PROP_LINE:
      set_string(value, s.line);
      break;
    case PROP_CREDENTIALS_FILE:
      set_string(value, s.credentials_file);
      break;
    case PROP_CA_FILE:
      set_string(value, s.ca_file);
      break;
    case PROP_CERT_FILE:
      set_string(value, s.cert_file);
      break;
    case PROP_KEY_FILE:
      set_string(value, s.key_file);
      break;
    case PROP_SPOOL_LOCATION:
      set_string(value, s.spool_location);
      break;
    case PROP_SPOOL_MAX_MB:
      g_value_set_double(value, s.spool_max_mb);
      break;
    case PROP_RESEND_SECONDS:
      g_value_set_double(value, s.resend_seconds);
      break;
    case PROP_SNAPSHOT_SECONDS:
      g_value_set_double(value, s.snapshot_seconds);
      break;
    case PROP_KERNELS:
      g_value_set_boolean(value, s.kernels);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

// The default spool folder: one per line, in the user's state folder.
static std::string default_spool_location(const std::string& line) {
  gchar* path = g_build_filename(g_get_user_state_dir(), "rice", "spool", line.c_str(), nullptr);
  std::string out = path;
  g_free(path);
  return out;
}

// The publisher's news as messages: refusals are errors, outages warnings.
static void post_notice(GstRicePublish* self, const rice::PublisherNotice& n) {
  using Kind = rice::PublisherNotice::Kind;
  switch (n.kind) {
    case Kind::refused:
      GST_ELEMENT_ERROR(self, RESOURCE, NOT_AUTHORIZED, ("%s", n.message.c_str()), (nullptr));
      break;
    case Kind::tls_failed:
      GST_ELEMENT_ERROR(self, RESOURCE, OPEN_READ_WRITE, ("%s", n.message.c_str()), (nullptr));
      break;
    case Kind::spool_failed:
      GST_ELEMENT_ERROR(self, RESOURCE, READ, ("%s", n.message.c_str()), ("spool-location"));
      break;
    case Kind::unreachable:
    case Kind::lost:
      GST_ELEMENT_WARNING(self, RESOURCE, OPEN_READ_WRITE, ("%s", n.message.c_str()),
                          ("batch lines wait in the spool until the broker is back"));
      break;
    case Kind::connected:
      GST_INFO_OBJECT(self, "%s", n.message.c_str());
      break;
  }
}

static gboolean gst_rice_publish_start(GstBaseTransform* trans) {
  GstRicePublish* self = GST_RICE_PUBLISH(trans);
  auto st = std::make_unique<PublishState>();
  st->settings = rice_settings_copy(self, self->settings);
  const PublishSettings& s = st->settings;
  const std::string& broker = s.broker;
  const std::string& prefix = s.topic_prefix;
  const std::string line = !s.line.empty() ? s.line : g_get_host_name();
  const std::string& credentials_file = s.credentials_file;
  rice::PublisherSettings settings;
  settings.ca_file = s.ca_file;
  settings.cert_file = s.cert_file;
  settings.key_file = s.key_file;
  settings.resend_window = std::chrono::milliseconds((int64_t)std::llround(s.resend_seconds * 1000.0));
  const std::string spool_location = !s.spool_location.empty() ? s.spool_location : default_spool_location(line);

  try {
    settings.broker = rice::parse_broker_address(broker);
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, SETTINGS, ("Invalid broker: %s", e.what()), (nullptr));
    return FALSE;
  }
  if (settings.cert_file.empty() != settings.key_file.empty()) {
    GST_ELEMENT_ERROR(self, RESOURCE, SETTINGS, ("cert-file and key-file go together: set both or neither"), (nullptr));
    return FALSE;
  }
  if (!settings.broker.tls && !(settings.ca_file.empty() && settings.cert_file.empty()))
    GST_ELEMENT_WARNING(self, RESOURCE, SETTINGS,
                        ("ca-file, cert-file and key-file are for TLS, but the broker %s is mqtt://",
                         rice::to_string(settings.broker).c_str()),
                        ("use mqtts://host:port to connect with TLS"));
  if (!credentials_file.empty()) {
    try {
      const rice::Credentials c = rice::read_credentials_file(credentials_file);
      settings.user = c.user;
      settings.password = c.password;
      if (c.readable_by_others)
        GST_ELEMENT_WARNING(self, RESOURCE, SETTINGS,
                            ("The credentials file %s can be read by other users", credentials_file.c_str()),
                            ("chmod 600 it"));
    } catch (const std::exception& e) {
      GST_ELEMENT_ERROR(self, RESOURCE, OPEN_READ, ("%s", e.what()), (nullptr));
      return FALSE;
    }
  }
  g_mkdir_with_parents(spool_location.c_str(), 0700);  // the default's parents may not exist yet; errors below
  try {
    st->spool = std::make_unique<rice::LineSpool>(spool_location, (uint64_t)(s.spool_max_mb * 1024 * 1024));
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, OPEN_READ_WRITE, ("Cannot open the spool (spool-location): %s", e.what()),
                      (nullptr));
    return FALSE;
  }
  if (st->spool->torn_lines_dropped() + st->spool->unreadable_lines_dropped() > 0)
    GST_ELEMENT_WARNING(
        self, RESOURCE, READ,
        ("The spool %s held %zu torn and %zu unreadable lines (a crash while writing); dropped them",
         spool_location.c_str(), st->spool->torn_lines_dropped(), st->spool->unreadable_lines_dropped()),
        (nullptr));
  GST_INFO_OBJECT(self, "spool %s: %zu lines waiting from an earlier run, %zu acknowledged ones kept to send again",
                  spool_location.c_str(), st->spool->undelivered_lines(), st->spool->kept_lines());

  st->stream_id = rice::make_stream_id();
  st->line = line;
  const std::string base = prefix + "/" + line + "/";
  st->batch_topic = base + "batch";
  st->health_topic = base + "health";
  st->image_topic = base + "image";
  st->kernels_topic = base + "kernels";
  settings.status_topic = base + "status";
  settings.client_id = "ricepublish-" + line + "-" + st->stream_id.substr(0, 8);
  st->publisher = std::make_unique<rice::SpoolPublisher>(
      settings, *st->spool, st->spool_mutex, [self](const rice::PublisherNotice& n) { post_notice(self, n); });
  st->publisher->start();
  self->state = std::move(st);
  return TRUE;
}

static gboolean gst_rice_publish_stop(GstBaseTransform* trans) {
  GstRicePublish* self = GST_RICE_PUBLISH(trans);
  if (self->state) {
    self->state->publisher->stop(std::chrono::milliseconds(kStopDrainMs));
    GST_INFO_OBJECT(self,
                    "stopped; %zu lines left in the spool for the next run, %zu acknowledged ones kept to send "
                    "again; %" G_GUINT64_FORMAT " kernel lines dropped while not connected",
                    self->state->spool->undelivered_lines(), self->state->spool->kept_lines(),
                    (guint64)self->state->publisher->best_effort_dropped());
    self->state.reset();
  }
  self->have_info = FALSE;
  return TRUE;
}

// The identifying fields a consumer deduplicates by.
static std::string identity_fields(const PublishState* st) {
  return rice::JsonLineWriter().field("stream_id", st->stream_id).field("line", st->line).str();
}

// Spools the batch line and its health object; FALSE after an element error.
static gboolean spool_batch_line(GstRicePublish* self, const RiceBatchLine& batch_line) {
  PublishState* st = self->state.get();
  try {
    const std::string identity = identity_fields(st);
    const std::string payload = rice::json_prepend_fields(batch_line.json, identity);
    const std::optional<std::string> health = rice::json_top_level_value(batch_line.json, "health");
    size_t dropped = 0;
    uint64_t kept_dropped = 0;
    {
      std::lock_guard<std::mutex> lock(st->spool_mutex);
      dropped += st->spool->append(rice::spool_entry(st->batch_topic, payload));
      if (health && *health != "null") {
        const std::string with_batch = rice::JsonLineWriter()
                                           .field("stream_id", st->stream_id)
                                           .field("line", st->line)
                                           .field("batch", (uint64_t)batch_line.batch)
                                           .str();
        dropped +=
            st->spool->append(rice::spool_entry(st->health_topic, rice::json_prepend_fields(*health, with_batch)));
      }
      kept_dropped = st->spool->kept_lines_dropped();
    }
    if (kept_dropped > 0 && !st->window_squeeze_warned) {
      st->window_squeeze_warned = true;
      GST_ELEMENT_WARNING(self, RESOURCE, NO_SPACE_LEFT,
                          ("The spool is at spool-max-mb=%g: acknowledged lines leave before resend-seconds=%g is "
                           "over, so a broker killed before its next save may lose some",
                           st->settings.spool_max_mb, st->settings.resend_seconds),
                          ("raise spool-max-mb, or lower resend-seconds to the broker's autosave interval"));
    }
    if (dropped > 0)
      GST_ELEMENT_WARNING(
          self, RESOURCE, NO_SPACE_LEFT,
          ("The spool is over spool-max-mb=%g: dropped the %zu oldest lines not yet delivered", st->settings.spool_max_mb,
           dropped),
          ("broker %s unreachable for long; raise spool-max-mb to keep more", st->settings.broker.c_str()));
  } catch (const std::invalid_argument& e) {
    GST_ELEMENT_ERROR(self, STREAM, FORMAT,
                      ("Batch %" G_GUINT64_FORMAT " is not a JSON object line: %s", batch_line.batch, e.what()),
                      (nullptr));
    return FALSE;
  } catch (const std::exception& e) {
    GST_ELEMENT_ERROR(self, RESOURCE, WRITE,
                      ("Cannot spool batch %" G_GUINT64_FORMAT ": %s", batch_line.batch, e.what()), (nullptr));
    return FALSE;
  }
  return TRUE;
}

static gboolean gst_rice_publish_sink_event(GstBaseTransform* trans, GstEvent* event) {
  GstRicePublish* self = GST_RICE_PUBLISH(trans);
  RiceBatchLine batch_line;
  if (self->state && rice_batch_line_event_parse(event, &batch_line) && !spool_batch_line(self, batch_line)) {
    gst_event_unref(event);
    return FALSE;
  }
  return GST_BASE_TRANSFORM_CLASS(gst_rice_publish_parent_class)->sink_event(trans, event);
}

static gboolean gst_rice_publish_set_caps(GstBaseTransform* trans, GstCaps* incaps, GstCaps*) {
  GstRicePublish* self = GST_RICE_PUBLISH(trans);
  self->have_info = gst_video_info_from_caps(&self->info, incaps);
  return TRUE;
}

// The frame as a cv::Mat view for the snapshot, or an empty Mat for a format it cannot show.
static cv::Mat snapshot_view(GstVideoFrame* frame, rice::ChannelOrder* order) {
  int type = -1;
  *order = rice::ChannelOrder::bgr;
  switch (GST_VIDEO_FRAME_FORMAT(frame)) {
    case GST_VIDEO_FORMAT_GRAY8:
      type = CV_8UC1;
      break;
    case GST_VIDEO_FORMAT_GRAY16_LE:
      type = CV_16UC1;
      break;
    case GST_VIDEO_FORMAT_BGR:
      type = CV_8UC3;
      break;
    case GST_VIDEO_FORMAT_RGB:
      type = CV_8UC3;
      *order = rice::ChannelOrder::rgb;
      break;
    case GST_VIDEO_FORMAT_BGRx:
    case GST_VIDEO_FORMAT_BGRA:
      type = CV_8UC4;
      break;
    case GST_VIDEO_FORMAT_RGBx:
    case GST_VIDEO_FORMAT_RGBA:
      type = CV_8UC4;
      *order = rice::ChannelOrder::rgb;
      break;
    default:
      return cv::Mat();
  }
  return cv::Mat(GST_VIDEO_FRAME_HEIGHT(frame), GST_VIDEO_FRAME_WIDTH(frame), type,
                 GST_VIDEO_FRAME_PLANE_DATA(frame, 0), (size_t)GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0));
}

static void publish_snapshot(GstRicePublish* self, GstBuffer* buffer) {
  PublishState* st = self->state.get();
  const gint64 now_us = g_get_monotonic_time();
  if (st->settings.snapshot_seconds <= 0 || !self->have_info) return;
  if (st->last_snapshot_us >= 0 && now_us - st->last_snapshot_us < (gint64)(st->settings.snapshot_seconds * 1e6)) return;
  st->last_snapshot_us = now_us;
  GstVideoFrame frame;
  if (!gst_video_frame_map(&frame, &self->info, buffer, GST_MAP_READ)) return;
  rice::ChannelOrder order;
  const cv::Mat view = snapshot_view(&frame, &order);
  if (view.empty()) {
    if (!st->snapshot_format_warned)
      GST_ELEMENT_WARNING(self, STREAM, FORMAT,
                          ("No snapshots of %s frames", gst_video_format_to_string(GST_VIDEO_FRAME_FORMAT(&frame))),
                          ("snapshots take GRAY8, GRAY16_LE, BGR, RGB, BGRx, RGBx, BGRA or RGBA"));
    st->snapshot_format_warned = true;
  } else {
    try {
      const std::vector<uint8_t> jpeg = rice::encode_snapshot_jpeg(view, order);
      st->publisher->publish_latest(st->image_topic, std::string(jpeg.begin(), jpeg.end()));
    } catch (const std::exception& e) {
      GST_WARNING_OBJECT(self, "snapshot: %s", e.what());
    }
  }
  gst_video_frame_unmap(&frame);
}

static void publish_kernels(GstRicePublish* self, GstBuffer* buffer) {
  PublishState* st = self->state.get();
  RiceFrameMeta* meta = gst_buffer_get_rice_frame_meta(buffer);
  if (!meta || !meta->frame) return;
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  const int64_t pts_ns = GST_CLOCK_TIME_IS_VALID(pts) ? (int64_t)pts : -1;
  const std::string identity = identity_fields(st);
  for (guint i = 0; i < meta->frame->n_objects; ++i) {
    const std::string object_line =
        rice::object_record_to_json(rice_object_record(meta->frame, &meta->frame->objects[i], pts_ns));
    st->publisher->publish_best_effort(st->kernels_topic, rice::json_prepend_fields(object_line, identity));
  }
}

static GstFlowReturn gst_rice_publish_transform_ip(GstBaseTransform* trans, GstBuffer* buffer) {
  GstRicePublish* self = GST_RICE_PUBLISH(trans);
  if (!self->state) return GST_FLOW_OK;
  publish_snapshot(self, buffer);
  if (self->state->settings.kernels) publish_kernels(self, buffer);
  return GST_FLOW_OK;
}

static void gst_rice_publish_finalize(GObject* object) {
  GstRicePublish* self = GST_RICE_PUBLISH(object);
  rice_members_destroy(&self->settings, &self->state);
  G_OBJECT_CLASS(gst_rice_publish_parent_class)->finalize(object);
}

static void install_string(GObjectClass* klass, guint id, const char* name, const char* nick, const char* blurb,
                           const char* default_value, GParamFlags flags) {
  g_object_class_install_property(klass, id, g_param_spec_string(name, nick, blurb, default_value, flags));
}

static void gst_rice_publish_class_init(GstRicePublishClass* klass) {
  GObjectClass* gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass* element_class = GST_ELEMENT_CLASS(klass);
  GstBaseTransformClass* trans_class = GST_BASE_TRANSFORM_CLASS(klass);
  gobject_class->set_property = gst_rice_publish_set_property;
  gobject_class->get_property = gst_rice_publish_get_property;
  gobject_class->finalize = gst_rice_publish_finalize;
  const auto flags = (GParamFlags)(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  install_string(gobject_class, PROP_BROKER, "broker", "Broker",
                 "MQTT broker as mqtt://host:port, or mqtts://host:port for TLS",
                 DEFAULT_BROKER, flags);
  install_string(gobject_class, PROP_TOPIC_PREFIX, "topic-prefix", "Topic prefix",
                 "First topic levels: <topic-prefix>/<line>/batch, .../health, ...",
                 DEFAULT_TOPIC_PREFIX, flags);
  install_string(gobject_class, PROP_LINE, "line", "Production line",
                 "The production line's name, one topic level; unset: the host name", nullptr,
                 flags);
  install_string(gobject_class, PROP_CREDENTIALS_FILE, "credentials-file", "Credentials file",
                 "File of user=NAME and password=SECRET lines for the broker; unset: anonymous",
                 nullptr, flags);
  install_string(gobject_class, PROP_CA_FILE, "ca-file", "CA certificate file",
                 "PEM file of the CA of the broker's certificate, for mqtts://; unset: the system's",
                 nullptr, flags);
  install_string(gobject_class, PROP_CERT_FILE, "cert-file", "Client certificate file",
                 "PEM client certificate, with key-file; unset: none", nullptr, flags);
  install_string(gobject_class, PROP_KEY_FILE, "key-file", "Client key file",
                 "PEM private key of cert-file; unset: none", nullptr, flags);
  install_string(gobject_class, PROP_SPOOL_LOCATION, "spool-location", "Spool folder",
                 "Spool folder of undelivered lines; unset: one per line in the user's state folder",
                 nullptr, flags);
  g_object_class_install_property(
      gobject_class, PROP_SPOOL_MAX_MB,
      g_param_spec_double("spool-max-mb", "Spool limit (MB)",
                          "Largest size of the spool's undelivered lines, in MB; past it the oldest go", 0.001,
                          1e6, kDefaultSpoolMaxMb, flags));
  g_object_class_install_property(
      gobject_class, PROP_RESEND_SECONDS,
      g_param_spec_double("resend-seconds", "Resend window (s)",
                          "Seconds acknowledged lines stay spooled, sent again after each reconnection "
                          "(cover the broker's autosave interval); 0: none",
                          0.0, 1e7, kDefaultResendSeconds, flags));
  g_object_class_install_property(
      gobject_class, PROP_SNAPSHOT_SECONDS,
      g_param_spec_double("snapshot-seconds", "Snapshot interval (s)",
                          "Seconds between retained JPEG snapshots on .../image; 0: never",
                          0.0, 86400.0, kDefaultSnapshotSeconds, flags));
  g_object_class_install_property(
      gobject_class, PROP_KERNELS,
      g_param_spec_boolean("kernels", "Per-kernel lines",
                           "Also publish one line per object of every frame on .../kernels (not spooled)", FALSE,
                           flags));
  gst_element_class_add_static_pad_template(element_class, &sink_template);
  gst_element_class_add_static_pad_template(element_class, &src_template);
  gst_element_class_set_static_metadata(element_class, "Rice MQTT publisher", "Filter/Network",
                                        "Publishes ricebatch's batch lines, health, status and a snapshot to an "
                                        "MQTT broker, spooling on disk while the broker is away",
                                        "rice-broken project");
  trans_class->start = gst_rice_publish_start;
  trans_class->stop = gst_rice_publish_stop;
  trans_class->sink_event = gst_rice_publish_sink_event;
  trans_class->set_caps = gst_rice_publish_set_caps;
  trans_class->transform_ip = gst_rice_publish_transform_ip;
  trans_class->passthrough_on_same_caps = TRUE;
  trans_class->transform_ip_on_passthrough = TRUE;
  GST_DEBUG_CATEGORY_INIT(rice_publish_debug, "ricepublish", 0, "rice MQTT publisher");
}

static void gst_rice_publish_init(GstRicePublish* self) {
  rice_members_construct(&self->settings, &self->state);
  self->have_info = FALSE;
  gst_base_transform_set_in_place(GST_BASE_TRANSFORM(self), TRUE);
  gst_base_transform_set_passthrough(GST_BASE_TRANSFORM(self), TRUE);
}
