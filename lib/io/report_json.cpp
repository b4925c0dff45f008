#include "report_json.h"

#include "json_writer.h"

namespace rice {

std::string to_json_line(const ReportFields& fields) {
  JsonLineWriter w;
  for (const ReportField& f : fields) {
    const ReportValue& v = f.value;
    switch (v.kind) {
      case ReportValue::Kind::null: w.null_field(f.name); break;
      case ReportValue::Kind::boolean: w.field(f.name, v.boolean); break;
      case ReportValue::Kind::integer: w.field(f.name, v.integer); break;
      case ReportValue::Kind::unsigned_integer: w.field(f.name, v.unsigned_integer); break;
      case ReportValue::Kind::real: w.field(f.name, v.real, 7); break;
      case ReportValue::Kind::string: w.field(f.name, v.string); break;
      case ReportValue::Kind::real_array: w.raw_field(f.name, json_array(v.reals)); break;
      case ReportValue::Kind::unsigned_array: w.raw_field(f.name, json_array(v.unsigneds)); break;
      case ReportValue::Kind::json: w.raw_field(f.name, v.string); break;
      case ReportValue::Kind::warnings: {
        std::string array = "[";
        for (size_t i = 0; i < v.warnings.size(); ++i)
          array += (i ? "," : "") + std::string("{\"code\":") + json_quote(v.warnings[i].code.c_str()) +
                   ",\"message\":" + json_quote(v.warnings[i].message.c_str()) + "}";
        w.raw_field(f.name, array + "]");
        break;
      }
    }
  }
  return w.str();
}

}  // namespace rice
