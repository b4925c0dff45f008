/* The contract between ricebatch and the elements after it that carry its
 * batch lines on (ricepublish): each batch line, exactly as written to
 * report-location (docs/reports.md), travels downstream as a serialized
 * custom event "rice-batch-line" pushed by ricebatch when the batch closes,
 * before the buffer of the frame that closed it (and, for the partial batch
 * at end of stream, before EOS). An event rather than a meta, because the
 * last batch closes on EOS, when there is no buffer to carry it. Elements
 * that do not know the event pass it on. */
#pragma once

#include <gst/gst.h>

#include <string>

#define RICE_BATCH_LINE_EVENT_NAME "rice-batch-line"

struct RiceBatchLine {
  guint64 batch = 0;    /* the batch's 0-based index ("batch" in the line) */
  bool partial = false; /* the batch in progress at end of stream */
  std::string json;     /* the batch line, one JSON object without a newline */
};

/* A new custom downstream event carrying line. */
GstEvent* rice_batch_line_event_new(const RiceBatchLine& line);

/* True, with line filled, when event is a "rice-batch-line" event. */
bool rice_batch_line_event_parse(GstEvent* event, RiceBatchLine* line);
