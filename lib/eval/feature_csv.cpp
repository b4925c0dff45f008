#include "feature_csv.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rice {

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool parse_number(const std::string& field, double* out) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE) return false;
  *out = v;
  return true;
}

}  // namespace

FeatureCsv read_feature_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("feature CSV '" + path + "': cannot be opened");
  FeatureCsv csv;
  csv.path = path;
  std::string line;
  int line_no = 0;
  bool first_data_line = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(t);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    const auto where = [&] { return "feature CSV '" + path + "' line " + std::to_string(line_no) + ": "; };
    if (fields.size() < 2) throw std::runtime_error(where() + "needs a label and at least one value");
    double probe = 0.0;
    if (first_data_line && !parse_number(fields[1], &probe)) {  // header
      first_data_line = false;
      continue;
    }
    first_data_line = false;
    std::vector<double> values;
    for (size_t i = 1; i < fields.size(); ++i) {
      double v = 0.0;
      if (!parse_number(fields[i], &v) || !std::isfinite(v))
        throw std::runtime_error(where() + "'" + trim(fields[i]) + "' is not a finite number");
      values.push_back(v);
    }
    if (!csv.rows.empty() && values.size() != csv.rows.front().size())
      throw std::runtime_error(where() + std::to_string(values.size()) + " values, the first row has " +
                               std::to_string(csv.rows.front().size()));
    const std::string label = trim(fields[0]);
    if (label.empty()) throw std::runtime_error(where() + "empty label");
    csv.labels.push_back(label);
    csv.rows.push_back(std::move(values));
  }
  if (csv.rows.empty()) throw std::runtime_error("feature CSV '" + path + "': no data rows");
  return csv;
}

std::vector<LabelledVectors> labelled_feature_spaces(const std::vector<FeatureCsv>& files,
                                                     std::vector<std::string>* class_names) {
  if (files.empty()) throw std::runtime_error("no feature CSV file given");
  std::vector<std::string> names;
  std::vector<int> labels;
  for (const std::string& l : files.front().labels) {
    auto it = std::find(names.begin(), names.end(), l);
    if (it == names.end()) it = names.insert(names.end(), l);
    labels.push_back(static_cast<int>(it - names.begin()));
  }
  std::vector<LabelledVectors> spaces;
  for (const FeatureCsv& f : files) {
    if (f.labels != files.front().labels)
      throw std::runtime_error("feature CSV '" + f.path + "' does not hold the same rows with the same labels as '" +
                               files.front().path + "'");
    LabelledVectors s;
    for (size_t i = 0; i < f.rows.size(); ++i) s.add(f.rows[i], labels[i]);
    s.num_classes = static_cast<int>(names.size());
    spaces.push_back(std::move(s));
  }
  if (class_names) *class_names = names;
  return spaces;
}

}  // namespace rice
