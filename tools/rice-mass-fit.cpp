// rice-mass-fit: fits the area-to-mass lines of thesis eq. 4.12 (Exp. 4.10)
// from weighed kernels and writes a mass model file for ricebatch.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"
#include "stats/mass_model.h"

namespace {

struct Row {
  double area, mass;
  std::string cls;
};

bool read_rows(const std::string& path, std::vector<Row>& rows, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open '" + path + "'";
    return false;
  }
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string a, m, c;
    std::getline(ss, a, ',');
    std::getline(ss, m, ',');
    std::getline(ss, c, ',');
    char* end_a = nullptr;
    char* end_m = nullptr;
    const double area = std::strtod(a.c_str(), &end_a), mass = std::strtod(m.c_str(), &end_m);
    if (a.empty() || m.empty() || *end_a || *end_m) {
      if (number == 1) continue;  // a header row
      error = path + ":" + std::to_string(number) + ": expected area_mm2,mass_mg[,class], got '" + line + "'";
      return false;
    }
    while (!c.empty() && (c.back() == ' ')) c.pop_back();
    while (!c.empty() && (c.front() == ' ')) c.erase(0, 1);
    if (!c.empty() && c != "broken" && c != "head") {
      error = path + ":" + std::to_string(number) + ": class must be 'broken' or 'head', not '" + c + "'";
      return false;
    }
    rows.push_back({area, mass, c});
  }
  return true;
}

void print_fit(const char* name, const std::vector<Row>& rows, const char* cls, rice::LinearMass* out) {
  std::vector<double> a, m;
  for (const Row& r : rows)
    if (!cls || r.cls == cls) {
      a.push_back(r.area);
      m.push_back(r.mass);
    }
  if (a.size() < 3) {
    std::printf("%-8s %6zu  (too few kernels for a fit)\n", name, a.size());
    return;
  }
  const rice::MassFit f = rice::fit_mass_line(a, m);
  std::printf("%-8s %6zu %10.4f %10.4f %8.4f %10.3f\n", name, f.n, f.line.a, f.line.b, f.r2, f.residual_sd_mg);
  if (out) *out = f.line;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, kind = "both";
  rice_cli::Options cli("rice-mass-fit [OPTION...] FILE.csv",
                        "Fits kernel mass (mg) against calibrated area (mm^2), M = a A + b (thesis eq. 4.12,\n"
                        "Exp. 4.10), from a CSV of weighed kernels: area_mm2,mass_mg[,class] per line, class\n"
                        "'broken' or 'head' (a header row and lines starting with # are skipped). Prints a, b,\n"
                        "r^2 and the residual standard deviation for broken, head and both, in the form of\n"
                        "Table 4.10, and with --output writes a mass model file for ricebatch mass-model-file.");
  cli.text("output", "FILE", &output, "write the fitted model to this YAML file")
      .text("kind", "both|by-class", &kind, "which lines ricebatch should use");
  std::vector<std::string> files;
  bool stop = false;
  if (int rc = cli.parse(argc, argv, 1, &files, &stop); rc || stop) return rc;
  if (files.size() != 1) return cli.error("give exactly one CSV file");
  rice::MassModel model;
  try {
    model.kind = rice::parse_mass_model_kind(kind);
  } catch (const std::invalid_argument& e) {
    return cli.error(std::string("--kind: ") + e.what());
  }
  std::vector<Row> rows;
  std::string error;
  if (!read_rows(files[0], rows, error)) {
    std::fprintf(stderr, "rice-mass-fit: %s\n", error.c_str());
    return 1;
  }
  std::printf("%-8s %6s %10s %10s %8s %10s\n", "kernels", "n", "a (mg/mm2)", "b (mg)", "r^2", "sd (mg)");
  print_fit("broken", rows, "broken", &model.broken);
  print_fit("head", rows, "head", &model.head);
  try {
    print_fit("both", rows, nullptr, &model.both);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rice-mass-fit: %s\n", e.what());
    return 1;
  }
  if (!output.empty()) {
    try {
      rice::save_mass_model(output, model);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rice-mass-fit: %s\n", e.what());
      return 1;
    }
    std::printf("wrote %s (kind %s)\n", output.c_str(), rice::to_string(model.kind));
  }
  return 0;
}
