// The reports as CSV for spreadsheet users: a header row of field names, then
// one row per report. Arrays go into one cell, values separated by ';'.
// Empty cells for nulls.
#pragma once

#include <string>

#include "report_fields.h"

namespace rice {

std::string csv_header(const ReportFields& fields);
std::string csv_row(const ReportFields& fields);

}  // namespace rice
