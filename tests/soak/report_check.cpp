#include "report_check.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "eval/json_line_reader.h"

namespace rice_soak {

namespace {

constexpr size_t kMaxProblems = 20;  // enough to see what went wrong

void problem(ReportCheck& c, const std::string& what) {
  if (c.problems.size() < kMaxProblems) c.problems.push_back(what);
}

// Reads the file's lines; a last line without '\n' (cut short) is a problem.
std::vector<std::string> read_lines(const std::string& path, ReportCheck& c) {
  std::vector<std::string> lines;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem(c, path + ": cannot be opened");
    return lines;
  }
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      problem(c, path + ": the last line has no end (cut short): '" + text.substr(begin, 80) + "'");
      break;
    }
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  c.lines = lines.size();
  return lines;
}

bool whole_number(double v) { return std::isfinite(v) && v >= 0 && v == std::floor(v); }

// Splits one CSV row (RFC 4180 quoting, as lib/io/report_csv.cpp writes it).
bool split_csv(const std::string& row, std::vector<std::string>& cells) {
  cells.assign(1, "");
  bool quoted = false;
  for (size_t i = 0; i < row.size(); ++i) {
    const char ch = row[i];
    if (quoted) {
      if (ch == '"' && i + 1 < row.size() && row[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cells.back() += ch;
      }
    } else if (ch == '"' && cells.back().empty()) {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  return !quoted;
}

// Batch numbers 0, 1, 2, ... and only the last batch partial.
void check_batch_sequence(ReportCheck& c, const std::string& where, double batch, bool partial) {
  if (!whole_number(batch) || static_cast<uint64_t>(batch) != c.batches)
    problem(c, where + ": batch " + std::to_string(batch) + " where " + std::to_string(c.batches) +
                   " was due (a batch skipped or repeated)");
  if (c.last_partial) problem(c, where + ": a batch follows the partial one");
  c.last_partial = partial;
  c.batches++;
}

}  // namespace

ReportCheck check_batch_report(const std::string& path) {
  ReportCheck c;
  const std::vector<std::string> lines = read_lines(path, c);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    rice::JsonObject o;
    try {
      o = rice::parse_json_line(lines[i]);
    } catch (const std::exception& e) {
      problem(c, where + ": does not parse (" + e.what() + "): '" + lines[i].substr(0, 80) + "'");
      continue;
    }
    const auto partial = o.find("partial");
    if (partial == o.end() || partial->second.kind != rice::JsonValue::Kind::boolean) {
      problem(c, where + ": no boolean 'partial'");
      continue;
    }
    check_batch_sequence(c, where, rice::json_number(o, "batch"), partial->second.boolean);
    const double frames = rice::json_number(o, "frames"), objects = rice::json_number(o, "objects");
    if (!whole_number(frames) || !whole_number(objects)) {
      problem(c, where + ": 'frames' or 'objects' is not a count");
      continue;
    }
    c.frames += static_cast<uint64_t>(frames);
    c.objects += static_cast<uint64_t>(objects);
    if (!std::isfinite(rice::json_number(o, "singles"))) problem(c, where + ": no 'singles'");
  }
  return c;
}

void ObjectLineChecker::add(const std::string& line) {
  const std::string where = "object line " + std::to_string(check_.lines + 1);
  check_.lines++;
  rice::JsonObject o;
  try {
    o = rice::parse_json_line(line);
  } catch (const std::exception& e) {
    problem(check_, where + ": does not parse (" + e.what() + "): '" + line.substr(0, 80) + "'");
    return;
  }
  const double frame = rice::json_number(o, "frame"), id = rice::json_number(o, "id");
  if (!whole_number(frame) || !whole_number(id)) {
    problem(check_, where + ": 'frame' or 'id' is not an index");
    return;
  }
  // Objects are numbered 0, 1, ... in each frame, and frames come in order.
  const int64_t f = static_cast<int64_t>(frame);
  const uint64_t expected_id = f == check_.last_frame ? in_frame_ : 0;
  if (f < check_.last_frame) problem(check_, where + ": frame " + std::to_string(f) + " after a later one");
  if (static_cast<uint64_t>(id) != expected_id)
    problem(check_, where + ": object " + std::to_string(static_cast<uint64_t>(id)) + " of frame " +
                        std::to_string(f) + " where " + std::to_string(expected_id) + " was due (a line lost)");
  if (f != check_.last_frame) check_.frames++;
  in_frame_ = (f == check_.last_frame ? in_frame_ : 0) + 1;
  check_.last_frame = f;
  check_.objects++;
}

void ObjectLineChecker::finish(const std::string& unterminated_rest) {
  if (!unterminated_rest.empty())
    problem(check_, "the last object line has no end (cut short): '" + unterminated_rest.substr(0, 80) + "'");
}

ReportCheck check_object_report(const std::string& path) {
  ReportCheck lines_check;
  const std::vector<std::string> lines = read_lines(path, lines_check);
  ObjectLineChecker checker;
  for (const std::string& l : lines) checker.add(l);
  checker.finish("");
  ReportCheck c = checker.result();
  for (const std::string& p : lines_check.problems) problem(c, p);
  for (std::string& p : c.problems)
    if (p.rfind(path, 0) != 0) p = path + ": " + p;
  return c;
}

ReportCheck check_batch_csv(const std::string& path) {
  ReportCheck c;
  const std::vector<std::string> lines = read_lines(path, c);
  if (lines.empty()) return c;
  std::vector<std::string> header, cells;
  if (!split_csv(lines[0], header)) problem(c, path + ":1: the header does not parse");
  size_t batch_col = header.size(), partial_col = header.size();
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "batch") batch_col = i;
    if (header[i] == "partial") partial_col = i;
  }
  if (batch_col == header.size() || partial_col == header.size()) {
    problem(c, path + ":1: no 'batch' or 'partial' column in the header");
    return c;
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    if (!split_csv(lines[i], cells) || cells.size() != header.size()) {
      problem(c, where + ": " + std::to_string(cells.size()) + " cells where the header has " +
                     std::to_string(header.size()) + ": '" + lines[i].substr(0, 80) + "'");
      continue;
    }
    char* end = nullptr;
    const double batch = std::strtod(cells[batch_col].c_str(), &end);
    check_batch_sequence(c, where, end && *end == '\0' && !cells[batch_col].empty() ? batch : NAN,
                         cells[partial_col] == "true");
  }
  return c;
}

}  // namespace rice_soak
