// Kernel mass from calibrated area (thesis §4.5, eq. 4.12): M = a A + b, with
// A in mm^2 and M in mg.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "../core/object.h"

namespace rice {

struct LinearMass {
  double a = 1.8065;   // mg per mm^2; Table 4.10, "All" column, both broken and head
  double b = -2.2819;  // mg
  double mass_mg(double area_mm2) const { return a * area_mm2 + b; }
};

enum class MassModelKind {
  both,      // one line for every kernel (Table 4.10 "Both")
  by_class,  // the broken line for broken kernels, the head line for head kernels
};

// Table 4.10, column "All" (a mixed population of Basmati, TNDLX, Kranti, BPT, ASD16).
struct MassModel {
  MassModelKind kind = MassModelKind::both;
  LinearMass both{1.8065, -2.2819};     // r^2 = 0.9267
  LinearMass broken{1.8804, -2.3564};   // r^2 = 0.9191
  LinearMass head{2.1805, -6.4688};     // r^2 = 0.8762

  // Mass in mg of a kernel of the given area and class. The line can go
  // negative for very small areas (b < 0); a kernel's mass is never below 0,
  // so it is clamped there.
  double mass_mg(double area_mm2, GrainClass grain_class) const;
};

const char* to_string(MassModelKind kind);
// "both" or "by-class"; throws std::invalid_argument otherwise.
MassModelKind parse_mass_model_kind(const std::string& name);

// A simulated kernel's true mass: the model's mass times (1 + e), e normal
// with standard deviation relative_sd (clipped at -0.9), so that masses
// scatter about the line as a balance would find them.
double simulated_kernel_mass_mg(double area_mm2, GrainClass grain_class, const MassModel& model, double relative_sd,
                                std::mt19937_64& rng);

// Least-squares fit of eq. 4.12 (Exp. 4.10).
struct MassFit {
  LinearMass line;
  double r2 = 0.0;
  double residual_sd_mg = 0.0;  // standard deviation of the residuals (n - 2 degrees of freedom)
  size_t n = 0;
};
// Throws std::invalid_argument for fewer than 3 points, mismatched sizes or
// areas that are all equal.
MassFit fit_mass_line(const std::vector<double>& areas_mm2, const std::vector<double>& masses_mg);

// Model files (YAML, versioned): `version: 1`, `kind: both|by-class`, and
// `both`, `broken`, `head` each with `a` and `b`. Throws std::runtime_error
// naming the file and the problem.
MassModel load_mass_model(const std::string& path);
void save_mass_model(const std::string& path, const MassModel& model);

}  // namespace rice
