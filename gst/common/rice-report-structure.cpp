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
      case Kind::string:
      case Kind::json: gst_structure_set(s, f.name, G_TYPE_STRING, v.string.c_str(), nullptr); break;
      case Kind::warnings: {
        // A GstValueArray of "warning" structures with code and message.
        GValue array = G_VALUE_INIT;
        gst_value_array_init(&array, 0);
        for (const rice::BatchWarning& w : v.warnings) {
          GValue item = G_VALUE_INIT;
          g_value_init(&item, GST_TYPE_STRUCTURE);
          g_value_take_boxed(&item, gst_structure_new("warning", "code", G_TYPE_STRING, w.code.c_str(), "message",
                                                      G_TYPE_STRING, w.message.c_str(), nullptr));
          gst_value_array_append_and_take_value(&array, &item);
        }
        gst_structure_take_value(s, f.name, &array);
        break;
      }
      case Kind::real_array:
      case Kind::unsigned_array: {
        // Arrays become GstValueArray (gst_structure_get_array); NaN entries stay NaN.
        GValue array = G_VALUE_INIT;
        gst_value_array_init(&array, 0);
        const size_t n = v.kind == Kind::real_array ? v.reals.size() : v.unsigneds.size();
        for (size_t i = 0; i < n; ++i) {
          GValue item = G_VALUE_INIT;
          if (v.kind == Kind::real_array) {
            g_value_init(&item, G_TYPE_DOUBLE);
            g_value_set_double(&item, v.reals[i]);
          } else {
            g_value_init(&item, G_TYPE_UINT64);
            g_value_set_uint64(&item, v.unsigneds[i]);
          }
          gst_value_array_append_and_take_value(&array, &item);
        }
        gst_structure_take_value(s, f.name, &array);
        break;
      }
    }
  }
}
