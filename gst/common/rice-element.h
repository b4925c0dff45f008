/* Glue shared by the measuring elements: caps, the caps check that names the
 * accepted formats, and debug helpers. No algorithms here.
 *
 * The measuring chain takes GRAY8 (Mono8 cameras) and GRAY16_LE (Mono10/12/16
 * cameras: aravissrc maps all three to GRAY16_LE, Mono12 data occupying
 * 0..4095). ricesegment bins a 16-bit frame over its occupied range
 * (lib/segment/grey_binning.h); ricecalib (target dots) and ricelength (the
 * sub-pixel edge) read either depth as it is; the other stages read only the
 * meta. */
#pragma once

#include <gst/gst.h>
#include <gst/video/video.h>

#define RICE_MEASURING_CAPS                                                      \
  "video/x-raw, format = (string) { GRAY8, GRAY16_LE }, width = (int) [ 1, 32767 ], " \
  "height = (int) [ 1, 32767 ], framerate = (fraction) [ 0/1, MAX ]"

/* For messages: the accepted formats, as a user would write them in caps. */
#define RICE_MEASURING_FORMATS "GRAY8 or GRAY16_LE"

/* Installs the measuring caps as "sink" and "src" always pad templates. */
void rice_element_class_add_measuring_pad_templates(GstElementClass* klass);

/* For GstBaseTransform::sink_event: a CAPS event with a format the element does
 * not accept becomes an element error naming the accepted formats, instead of a
 * bare not-negotiated. Returns FALSE when it posted the error. */
gboolean rice_element_check_caps_event(GstBaseTransform* trans, GstEvent* event);

/* A property value that set_property refused, with a warning naming it. */
#define RICE_WARN_REFUSED(obj, prop_name, fmt, ...)                                       \
  GST_ELEMENT_WARNING(obj, LIBRARY, SETTINGS, ("Invalid value for property '%s'", prop_name), \
                      (fmt, __VA_ARGS__))

/* For GstBaseTransform::query on the sink pad: a caps query whose filter
 * cannot meet the accepted format (upstream insists on another format) is
 * answered with the filter itself, so that linking succeeds and the caps event
 * that follows reaches rice_element_check_caps_event, which stops the stream
 * with an error naming the accepted format. Any other caps query is left to
 * the default handler (returns FALSE). */
gboolean rice_element_answer_incompatible_caps_query(GstPadDirection direction, GstQuery* query);

/* After the default handler answered a caps query on either pad without a
 * filter (the check gst_pad_link makes, which gst-launch's "a ! caps ! b"
 * runs before any data flows): appends a structure "video/x-raw" of any format
 * after the answer, so that the link succeeds and a colour format is refused
 * by the caps event with the message naming the accepted formats, instead of
 * GStreamer's bare "can't handle caps" (both pads: the next link in the
 * line, from this element's source pad, is checked the same way, with the
 * colour caps upstream). The accepted formats stay first, so
 * whoever fixates the answer picks them; filtered queries (negotiation, e.g.
 * videoconvert choosing its output) are not touched. */
void rice_element_extend_unfiltered_caps_answer(GstPadDirection direction, GstQuery* query);

/* For GstBaseTransform::accept_caps: lets raw video of any format through on
 * the sink pad, for the same reason. Returns TRUE when it decided. */
gboolean rice_element_accept_any_raw_video(GstPadDirection direction, GstCaps* caps, gboolean* accepted);

/* Sets timestamp, stream-time and running-time of ts (in trans's segment) on
 * structure, the times every element message carries (GUIDE convention 4). */
void rice_structure_set_times(GstBaseTransform* trans, GstStructure* structure, GstClockTime ts);
