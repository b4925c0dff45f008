/* Report fields (lib/io/report_fields.h) into a GstStructure, for bus
 * messages. Null fields are left out. */
#pragma once

#include <gst/gst.h>

#include "io/report_fields.h"

void rice_structure_set_report_fields(GstStructure* structure, const rice::ReportFields& fields);
