#include "mass_model.h"

#include "../io/checked_file_node.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include "core/math_constants.h"

namespace rice {

namespace {
constexpr int kMassModelVersion = 1;
}

double MassModel::mass_mg(double area_mm2, GrainClass grain_class) const {
  const LinearMass& line =
      kind == MassModelKind::both ? both : (grain_class == GrainClass::broken ? broken : head);
  return std::max(0.0, line.mass_mg(area_mm2));
}

const char* to_string(MassModelKind kind) { return kind == MassModelKind::both ? "both" : "by-class"; }

MassModelKind parse_mass_model_kind(const std::string& name) {
  if (name == "both") return MassModelKind::both;
  if (name == "by-class") return MassModelKind::by_class;
  throw std::invalid_argument("mass model kind must be 'both' or 'by-class', not '" + name + "'");
}

double simulated_kernel_mass_mg(double area_mm2, GrainClass grain_class, const MassModel& model, double relative_sd,
                                std::mt19937_64& rng) {
  if (!(relative_sd >= 0.0)) throw std::invalid_argument("relative mass scatter must be >= 0");
  // Box-Muller from the engine's raw output, so the draw is the same on every standard library.
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
  const double e = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2) * relative_sd;
  return model.mass_mg(area_mm2, grain_class) * (1.0 + std::max(-0.9, e));
}

MassFit fit_mass_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_mass_line: areas and masses differ in number");
  if (x.size() < 3) throw std::invalid_argument("fit_mass_line: at least 3 (area, mass) points are needed");
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0)) throw std::invalid_argument("fit_mass_line: all areas are equal, no line can be fitted");
  MassFit f;
  f.n = x.size();
  f.line.a = sxy / sxx;
  f.line.b = my - f.line.a * mx;
  double sse = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - f.line.mass_mg(x[i]);
    sse += r * r;
  }
  f.r2 = syy > 0 ? 1.0 - sse / syy : 1.0;
  f.residual_sd_mg = std::sqrt(sse / (n - 2.0));
  return f;
}

namespace {

MassModel read_mass_model(const cv::FileNode& root, const std::string& path) {
  if (root["version"].empty() || static_cast<int>(root["version"]) != kMassModelVersion)
    throw std::runtime_error("mass model file '" + path + "': expected version: " + std::to_string(kMassModelVersion));
  MassModel m;
  if (!root["kind"].empty()) {
    try {
      m.kind = parse_mass_model_kind(static_cast<std::string>(root["kind"]));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("mass model file '" + path + "': " + e.what());
    }
  }
  auto read_line = [&](const char* name, LinearMass& line) {
    const cv::FileNode node = root[name];
    if (node.empty()) return;
    if (node["a"].empty() || node["b"].empty() || !(node["a"].isReal() || node["a"].isInt()))
      throw std::runtime_error("mass model file '" + path + "': '" + name + "' needs numbers a and b");
    line.a = static_cast<double>(node["a"]);
    line.b = static_cast<double>(node["b"]);
    if (!std::isfinite(line.a) || !std::isfinite(line.b))
      throw std::runtime_error("mass model file '" + path + "': '" + name + "' a and b must be finite");
  };
  read_line("both", m.both);
  read_line("broken", m.broken);
  read_line("head", m.head);
  return m;
}

}  // namespace

MassModel load_mass_model(const std::string& path) {
  if (const std::string problem = yaml_text_problem(path); !problem.empty())
    throw std::runtime_error("mass model file '" + path + "': " + problem);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw std::runtime_error("cannot be opened");
  } catch (const cv::Exception&) {
    throw std::runtime_error("mass model file '" + path + "' is not a readable YAML/JSON file");
  } catch (const std::runtime_error&) {
    throw std::runtime_error("mass model file '" + path + "' cannot be opened");
  } catch (const std::exception& e) {  // OpenCV's parser lets std::length_error out on some broken keys
    throw std::runtime_error("mass model file '" + path + "' is not a readable YAML/JSON file (the parser said: " +
                             e.what() + ")");
  }
  try {
    return read_mass_model(fs.root(), path);
  } catch (const cv::Exception& e) {  // a node read as what it is not (the top level not a map, ...)
    throw std::runtime_error("mass model file '" + path + "' is not a mass model: " + e.err);
  }
}

void save_mass_model(const std::string& path, const MassModel& model) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML))
      throw std::runtime_error("mass model file '" + path + "' cannot be written");
  } catch (const cv::Exception&) {
    throw std::runtime_error("mass model file '" + path + "' cannot be written");
  }
  fs << "version" << kMassModelVersion;
  fs << "units" << "area mm^2 -> mass mg: M = a A + b (thesis eq. 4.12)";
  fs << "kind" << to_string(model.kind);
  for (const auto& [name, line] :
       {std::pair<const char*, const LinearMass&>{"both", model.both}, {"broken", model.broken}, {"head", model.head}}) {
    fs << name << "{" << "a" << line.a << "b" << line.b << "}";
  }
}

}  // namespace rice
