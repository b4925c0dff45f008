#include "stats/mass_model.h"

#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rice;

TEST(MassModel, DefaultsAreTable410AllColumn) {
  const MassModel m;
  EXPECT_EQ(m.kind, MassModelKind::both);
  EXPECT_DOUBLE_EQ(m.both.a, 1.8065);
  EXPECT_DOUBLE_EQ(m.both.b, -2.2819);
  EXPECT_DOUBLE_EQ(m.broken.a, 1.8804);
  EXPECT_DOUBLE_EQ(m.head.b, -6.4688);
  // A 10 mm^2 kernel: 18.065 - 2.2819 = 15.7831 mg.
  EXPECT_NEAR(m.mass_mg(10.0, GrainClass::head), 15.7831, 1e-9);
}

TEST(MassModel, ByClassPicksTheLineAndNeverGoesNegative) {
  MassModel m;
  m.kind = MassModelKind::by_class;
  EXPECT_NEAR(m.mass_mg(10.0, GrainClass::head), 2.1805 * 10 - 6.4688, 1e-9);
  EXPECT_NEAR(m.mass_mg(3.0, GrainClass::broken), 1.8804 * 3 - 2.3564, 1e-9);
  EXPECT_EQ(m.mass_mg(0.5, GrainClass::broken), 0.0);  // the line is negative below 1.25 mm^2
}

TEST(MassFit, RecoversAnExactLine) {
  const std::vector<double> a = {2, 4, 6, 8, 10};
  std::vector<double> m;
  for (double x : a) m.push_back(1.5 * x - 1.0);
  const MassFit f = fit_mass_line(a, m);
  EXPECT_NEAR(f.line.a, 1.5, 1e-12);
  EXPECT_NEAR(f.line.b, -1.0, 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_NEAR(f.residual_sd_mg, 0.0, 1e-9);
}

TEST(MassFit, ByHandWithScatter) {
  // x = 0,1,2,3; y = 1,2,2,4: mean x 1.5, mean y 2.25; Sxx = 5, Sxy = 4.5, Syy = 4.75.
  // a = 0.9, b = 0.9; SSE = Syy - a Sxy = 0.7; r^2 = 1 - 0.7/4.75.
  const MassFit f = fit_mass_line({0, 1, 2, 3}, {1, 2, 2, 4});
  EXPECT_NEAR(f.line.a, 0.9, 1e-12);
  EXPECT_NEAR(f.line.b, 0.9, 1e-12);
  EXPECT_NEAR(f.r2, 1.0 - 0.7 / 4.75, 1e-12);
  EXPECT_NEAR(f.residual_sd_mg, std::sqrt(0.7 / 2), 1e-12);
}

TEST(MassFit, RefusesTooLittleData) {
  EXPECT_THROW(fit_mass_line({1, 2}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(fit_mass_line({1, 1, 1}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(fit_mass_line({1, 2, 3}, {1, 2}), std::invalid_argument);
}

TEST(MassModelFile, RoundTripAndErrors) {
  const std::string path = testing::TempDir() + "mass_model_test.yaml";
  MassModel m;
  m.kind = MassModelKind::by_class;
  m.broken = {1.1, -0.5};
  save_mass_model(path, m);
  const MassModel back = load_mass_model(path);
  EXPECT_EQ(back.kind, MassModelKind::by_class);
  EXPECT_DOUBLE_EQ(back.broken.a, 1.1);
  EXPECT_DOUBLE_EQ(back.broken.b, -0.5);
  EXPECT_THROW(load_mass_model(testing::TempDir() + "does-not-exist.yaml"), std::runtime_error);
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("%YAML:1.0\nversion: 7\n", f);
  std::fclose(f);
  try {
    load_mass_model(path);
    FAIL() << "version 7 accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos);
  }
  std::remove(path.c_str());
}

namespace {

// Writes text as a mass model file and returns the error loading it ("" if none).
std::string load_error_of(const std::string& name, const char* text, std::string& path) {
  path = testing::TempDir() + name;
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return "cannot write " + path;
  std::fputs(text, f);
  std::fclose(f);
  std::string what;
  try {
    load_mass_model(path);
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}

}  // namespace

// Found by fuzz_mass_model (docs/robustness.md): a file whose top level is not
// a map made OpenCV's node lookup throw an assertion that named no file.
TEST(MassModel, AFileThatIsNotAMapIsRefusedNamingTheFile) {
  std::string path;
  const std::string what =
      load_error_of("mass_not_a_map.yaml", "%YAML:1.0\n---\n- version: 1\n- both: { a: 1.8, b: -2.2 }\n", path);
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("is not a mass model"), std::string::npos) << what;
}

// Found by fuzz_mass_model: a key that is only a colon makes OpenCV's YAML
// parser throw std::length_error ("basic_string::_M_create"), which escaped
// with no file named.
TEST(MassModel, AKeyOpenCVCannotParseIsAnErrorNamingTheFile) {
  std::string path;
  const std::string what = load_error_of(
      "mass_broken_key.yaml",
      "%YAML:1.0\n---\nversion: 1\nkind: by_class\nboth:\n   a: 1.8065\n   b: -2.2819\nbroken:\n"
      "   a: 1.8804\n   : 2.1805\n   b: -6.4688\n",
      path);
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("is not a readable YAML/JSON file"), std::string::npos) << what;
}
