/* The simulator's truth of a frame on its buffer: the one contract between
 * ricesimsrc (which writes it) and the elements and tests that read it.
 * Carried as the RiceSimTruthMeta's "rice-sim-truth" structure (field names:
 * docs/reports.md), written and read only through this pair. */
#pragma once

#include <gst/gst.h>

#include "sim/frame_truth.h"

/* Attaches truth to buffer (which must be writable); FALSE when it cannot. */
gboolean rice_sim_truth_set(GstBuffer* buffer, const rice::sim::FrameTruth& truth);

/* Reads the truth a buffer carries into *truth; FALSE when it has none. */
gboolean rice_sim_truth_get(GstBuffer* buffer, rice::sim::FrameTruth* truth);

/* Reads only the frame's counts into *counts (what a batch needs, every
 * frame), leaving the kernels' structures alone; FALSE when it has none. */
gboolean rice_sim_truth_get_counts(GstBuffer* buffer, rice::sim::FrameTruthCounts* counts);
