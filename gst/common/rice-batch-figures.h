/* The latest batch figures on a buffer: the one contract between ricebatch
 * (which attaches them to every buffer it passes on) and riceoverlay (which
 * draws them; no element recomputes them). Carried as a GstCustomMeta named
 * RICE_BATCH_FIGURES_META_NAME holding a "rice-batch-figures" structure,
 * written and read only through this pair. */
#pragma once

#include <gst/gst.h>

#include <cmath>
#include <string>

#define RICE_BATCH_FIGURES_META_NAME "RiceBatchFiguresMeta"

struct RiceBatchFigures {
  bool has_batch = false;         // a batch has closed
  guint64 batch = 0;              // the last closed batch's 0-based index
  guint64 kernels = 0;            // its measured kernels
  double broken_pct = NAN;        // its broken % by count (thesis §4.1)
  double broken_pct_ci95 = NAN;   // and the 95 % half-width
  bool partial = false;           // closed early (end of stream)
  guint64 kernels_in_progress = 0;  // measured kernels of the batch now filling
  std::string warnings;           // the batch's warning codes, ", " between them
};

/* Attaches (or replaces) the figures on buffer (writable); FALSE when it cannot. */
gboolean rice_batch_figures_set(GstBuffer* buffer, const RiceBatchFigures& figures);

/* Reads a buffer's figures into *figures; FALSE when no ricebatch ran upstream. */
gboolean rice_batch_figures_get(GstBuffer* buffer, RiceBatchFigures* figures);
