#include "broker_message.h"

#include <json-glib/json-glib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>

#include "io/json_writer.h"

namespace rice_dashboard {

namespace {

struct GObjectUnref {
  void operator()(gpointer object) const { g_object_unref(object); }
};
using ParserPtr = std::unique_ptr<JsonParser, GObjectUnref>;

// True when every number under node is finite (json-glib reads 1e400 as
// infinity and would write it back as "inf.0", which is not JSON).
bool all_finite(JsonNode* node) {
  switch (JSON_NODE_TYPE(node)) {
    case JSON_NODE_VALUE:
      return json_node_get_value_type(node) != G_TYPE_DOUBLE || std::isfinite(json_node_get_double(node));
    case JSON_NODE_ARRAY: {
      JsonArray* array = json_node_get_array(node);
      for (guint i = 0; i < json_array_get_length(array); ++i)
        if (!all_finite(json_array_get_element(array, i))) return false;
      return true;
    }
    case JSON_NODE_OBJECT: {
      bool finite = true;
      json_object_foreach_member(
          json_node_get_object(node),
          [](JsonObject*, const gchar*, JsonNode* member, gpointer result) {
            if (!all_finite(member)) *static_cast<bool*>(result) = false;
          },
          &finite);
      return finite;
    }
    case JSON_NODE_NULL:
      return true;
  }
  return true;
}

// True when something other than white space follows the first top-level
// object or array of text: json-glib reads "{...} {...}" as the first object
// and drops the rest, which would lose a second batch line without a word.
bool trailing_content(const std::string& text) {
  int depth = 0;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == '\\')
        ++i;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;  // json-glib also reads single quotes
    else if (c == '{' || c == '[')
      ++depth;
    else if ((c == '}' || c == ']') && --depth == 0)
      return text.find_first_not_of(" \t\r\n", i + 1) != std::string::npos;
  }
  return false;
}

// Parses payload as one JSON object; what names the message in errors.
ParserPtr parse_object(const std::string& payload, const char* what) {
  if (payload.size() > kMaxJsonBytes)
    throw std::invalid_argument(std::string(what) + " is " + std::to_string(payload.size()) + " bytes, more than the " +
                                std::to_string(kMaxJsonBytes) + " accepted");
  if (!g_utf8_validate(payload.data(), static_cast<gssize>(payload.size()), nullptr))
    throw std::invalid_argument(std::string(what) + " is not UTF-8 text");
  ParserPtr parser(json_parser_new_immutable());
  GError* error = nullptr;
  if (!json_parser_load_from_data(parser.get(), payload.data(), static_cast<gssize>(payload.size()), &error)) {
    std::string message = std::string(what) + " is not JSON: " + error->message;
    g_error_free(error);
    throw std::invalid_argument(message);
  }
  JsonNode* root = json_parser_get_root(parser.get());
  if (!root || !JSON_NODE_HOLDS_OBJECT(root)) throw std::invalid_argument(std::string(what) + " is not a JSON object");
  if (trailing_content(payload))
    throw std::invalid_argument(std::string(what) +
                                " is not JSON: more follows the first object (one object per message)");
  if (!all_finite(root)) throw std::invalid_argument(std::string(what) + " holds a number out of range");
  return parser;
}

// The shortest of %.15g / %.17g that reads back as the same double, so a
// batch line's 11.2 stays 11.2 (json-glib's own writer gives 11.199999999999999).
std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value);
  if (std::strtod(text, nullptr) != value) std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// JSON text of node on one line; every number finite (all_finite).
void encode(JsonNode* node, std::string& out) {
  switch (JSON_NODE_TYPE(node)) {
    case JSON_NODE_NULL:
      out += "null";
      return;
    case JSON_NODE_VALUE: {
      const GType type = json_node_get_value_type(node);
      if (type == G_TYPE_INT64)
        out += std::to_string(json_node_get_int(node));
      else if (type == G_TYPE_DOUBLE)
        out += number_text(json_node_get_double(node));
      else if (type == G_TYPE_BOOLEAN)
        out += json_node_get_boolean(node) ? "true" : "false";
      else
        out += rice::json_quote(json_node_get_string(node));
      return;
    }
    case JSON_NODE_ARRAY: {
      JsonArray* array = json_node_get_array(node);
      out += '[';
      for (guint i = 0; i < json_array_get_length(array); ++i) {
        if (i) out += ',';
        encode(json_array_get_element(array, i), out);
      }
      out += ']';
      return;
    }
    case JSON_NODE_OBJECT: {
      JsonObject* object = json_node_get_object(node);
      GList* members = json_object_get_members(object);  // in the order read
      out += '{';
      for (GList* m = members; m; m = m->next) {
        if (m != members) out += ',';
        const char* name = static_cast<const char*>(m->data);
        out += rice::json_quote(name);
        out += ':';
        encode(json_object_get_member(object, name), out);
      }
      out += '}';
      g_list_free(members);
      return;
    }
  }
}

std::string encode(JsonNode* node) {
  std::string out;
  encode(node, out);
  return out;
}

// The member as a number, NaN when absent, null or not a number.
double number_member(JsonObject* object, const char* name) {
  JsonNode* node = json_object_get_member(object, name);
  if (!node || !JSON_NODE_HOLDS_VALUE(node)) return std::numeric_limits<double>::quiet_NaN();
  const GType type = json_node_get_value_type(node);
  if (type == G_TYPE_INT64) return static_cast<double>(json_node_get_int(node));
  if (type == G_TYPE_DOUBLE) return json_node_get_double(node);
  return std::numeric_limits<double>::quiet_NaN();
}

// The bounds of an interval: read from its fields, else value ± half-width
// (clipped to 0..100 %), else NaN.
void interval(JsonObject* object, double value, const char* low_name, const char* high_name,
              const char* half_width_name, double* low, double* high) {
  *low = number_member(object, low_name);
  *high = number_member(object, high_name);
  const double half = number_member(object, half_width_name);
  if (std::isnan(*low) && std::isfinite(value) && std::isfinite(half)) *low = std::max(0.0, value - half);
  if (std::isnan(*high) && std::isfinite(value) && std::isfinite(half)) *high = std::min(100.0, value + half);
}

// The "batch" member: a non-negative integer, -1 when absent; throws for anything else.
int64_t batch_member(JsonObject* object, const char* what) {
  JsonNode* batch = json_object_get_member(object, "batch");
  if (!batch) return -1;
  if (!JSON_NODE_HOLDS_VALUE(batch) || json_node_get_value_type(batch) != G_TYPE_INT64 || json_node_get_int(batch) < 0)
    throw std::invalid_argument(std::string(what) + " has no \"batch\" field with a non-negative integer");
  return json_node_get_int(batch);
}

// The "stream_id" member as text (a string, or an integer's digits); "" when absent or null.
std::string stream_id_member(JsonObject* object, const char* what) {
  JsonNode* stream = json_object_get_member(object, "stream_id");
  if (!stream || JSON_NODE_HOLDS_NULL(stream)) return "";
  if (JSON_NODE_HOLDS_VALUE(stream) && json_node_get_value_type(stream) == G_TYPE_STRING)
    return json_node_get_string(stream);
  if (JSON_NODE_HOLDS_VALUE(stream) && json_node_get_value_type(stream) == G_TYPE_INT64)
    return std::to_string(json_node_get_int(stream));
  throw std::invalid_argument(std::string(what) + "'s \"stream_id\" is neither a string nor an integer");
}

}  // namespace

BatchMessage decode_batch(const std::string& payload) {
  ParserPtr parser = parse_object(payload, "batch message");
  JsonNode* root = json_parser_get_root(parser.get());
  JsonObject* object = json_node_get_object(root);
  BatchMessage message;

  message.batch = batch_member(object, "batch message");
  if (message.batch < 0) throw std::invalid_argument("batch message has no \"batch\" field with a non-negative integer");
  message.stream_id = stream_id_member(object, "batch message");

  TrendPoint& point = message.point;
  point.batch = message.batch;
  point.count_pct = number_member(object, "broken_pct_count");
  interval(object, point.count_pct, "broken_pct_count_wilson_low", "broken_pct_count_wilson_high",
           "broken_pct_count_ci95", &point.count_low, &point.count_high);
  point.mass_pct = number_member(object, "broken_pct_mass");
  interval(object, point.mass_pct, "broken_pct_mass_ci95_low", "broken_pct_mass_ci95_high", "broken_pct_mass_ci95",
           &point.mass_low, &point.mass_high);

  message.json = encode(root);
  return message;
}

HealthMessage decode_health(const std::string& payload) {
  ParserPtr parser = parse_object(payload, "health message");
  JsonNode* root = json_parser_get_root(parser.get());
  JsonObject* object = json_node_get_object(root);
  HealthMessage health;
  health.stream_id = stream_id_member(object, "health message");
  health.batch = batch_member(object, "health message");
  health.json = encode(root);
  return health;
}

std::string decode_status(const std::string& payload) {
  if (payload.size() > kMaxStatusBytes)
    throw std::invalid_argument("status message is " + std::to_string(payload.size()) + " bytes, more than the " +
                                std::to_string(kMaxStatusBytes) + " accepted");
  if (!g_utf8_validate(payload.data(), static_cast<gssize>(payload.size()), nullptr))
    throw std::invalid_argument("status message is not UTF-8 text");
  const size_t first = payload.find_first_not_of(" \t\r\n");
  const size_t last = payload.find_last_not_of(" \t\r\n");
  const std::string text = first == std::string::npos ? "" : payload.substr(first, last - first + 1);
  for (unsigned char c : text)
    if (c < 0x20 || c == 0x7f) throw std::invalid_argument("status message holds a control character");
  return text;
}

void check_jpeg(const std::string& payload) {
  if (payload.size() > kMaxImageBytes)
    throw std::invalid_argument("image message is " + std::to_string(payload.size()) + " bytes, more than the " +
                                std::to_string(kMaxImageBytes) + " accepted");
  if (payload.size() < 3 || static_cast<unsigned char>(payload[0]) != 0xFF ||
      static_cast<unsigned char>(payload[1]) != 0xD8 || static_cast<unsigned char>(payload[2]) != 0xFF)
    throw std::invalid_argument("image message is not a JPEG (it does not start with FF D8 FF)");
}

}  // namespace rice_dashboard
