#include "rice-report-structure.h"

void rice_structure_set_report_fields(GstStructure* s, const rice::ReportFields& fields) {
  using Kind = rice::ReportValue::Kind;
  for (const rice::ReportField& f : fields) {
    const rice::ReportValue& v = f.value;
    switch (v.kind) {
      case Kind::null: break;
      case Kind::boolean: gst_structure_set(s, f.name, G_TYPE_BOOLEAN, (gboolean)v.boolean, nullptr); break;
      case Kind::integer: gst_structure_set(s, f.name, G_TYPE_INT64, (gint64)v.integer, nullptr); break;
      case Kind::unsigned_integer:
        gst_structure_set(s, f.name, G_TYPE_UINT64, (guint64)v.unsigned_integer, nullptr);
        break;
      case Kind::real: gst_structure_set(s, f.name, G_TYPE_DOUBLE, v.real, nullptr); break;
      case Kind::string: gst_structure_set(s, f.name, G_TYPE_STRING, v.string.c_str(), nullptr); break;
    }
  }
}
