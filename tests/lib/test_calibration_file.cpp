#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "calib/calibration_file.h"
#include "calib/calibration_fit.h"
#include "calib_test_targets.h"

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rice_test_calibration_file_" + name)).string();
}

std::string error_of(const std::string& path) {
  try {
    rice::read_calibration_file(path);
  } catch (const rice::CalibrationFileError& e) {
    return e.what();
  }
  return "(no error)";
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

class RoundTrip : public ::testing::TestWithParam<rice::CalibrationMethod> {};

TEST_P(RoundTrip, ReadBackMapsEveryPointIdentically) {
  const auto t = calib_test::render(480, 360, calib_test::lens_8mm_for(480), 12.0);
  const rice::TargetDetection d = rice::detect_target(t.image, {});
  rice::CalibrationFitParams p;
  p.method = GetParam();
  const rice::Calibration written = rice::fit_calibration(d, t.image.size(), p);
  const rice::FiguresOfMerit f = rice::evaluate_calibration(d, written);
  const std::string path = temp_path(std::string(rice::to_string(GetParam())) + ".yaml");
  rice::write_calibration_file(path, written, &f);
  const rice::Calibration read = rice::read_calibration_file(path);
  EXPECT_EQ(read.method(), GetParam());
  EXPECT_EQ(read.image_size(), written.image_size());
  for (double y = -3.3; y < 370; y += 17.9)
    for (double x = -5.1; x < 490; x += 23.3) {
      const cv::Point2d a = written.to_mm({x, y}), b = read.to_mm({x, y});
      EXPECT_EQ(a.x, b.x) << x << "," << y;
      EXPECT_EQ(a.y, b.y) << x << "," << y;
    }
  rice::FiguresOfMerit back;
  ASSERT_TRUE(rice::read_calibration_figures(path, back));
  EXPECT_EQ(back.orthogonal.pairs, f.orthogonal.pairs);
  EXPECT_EQ(back.diagonal.eps_sigma_um, f.diagonal.eps_sigma_um);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Methods, RoundTrip,
                         ::testing::Values(rice::CalibrationMethod::uniform, rice::CalibrationMethod::prm,
                                           rice::CalibrationMethod::lse, rice::CalibrationMethod::slse,
                                           rice::CalibrationMethod::bdm));

TEST(CalibrationFile, FiguresOfMeritThatAreNotMapsAreRefusedNamingTheFile) {
  // Found by fuzz_calibration_file: one direction's figures a plain value.
  const std::string path = temp_path("bad_figures.yaml");
  rice::FiguresOfMerit f;
  f.pair_distance_mm = 12.0;
  rice::write_calibration_file(path, rice::Calibration::uniform(12.0, cv::Size(640, 480)), &f);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("   orthogonal:");
  ASSERT_NE(at, std::string::npos) << text;
  const size_t next = text.find("   diagonal:", at);
  ASSERT_NE(next, std::string::npos) << text;
  text.replace(at, next - at, "   orthogonal: 3\n");
  write_text(path, text);
  rice::FiguresOfMerit back;
  try {
    rice::read_calibration_figures(path, back);
    FAIL() << "no error";
  } catch (const rice::CalibrationFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("orthogonal"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(CalibrationFile, MissingFileIsNamed) {
  const std::string path = temp_path("does_not_exist.yaml");
  const std::string m = error_of(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("no such file"), std::string::npos) << m;
}

TEST(CalibrationFile, CorruptFileIsRefused) {
  const std::string path = temp_path("corrupt.yaml");
  write_text(path, "%YAML:1.0\n---\nformat: [ unclosed\n");
  const std::string m = error_of(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("corrupt"), std::string::npos) << m;
  std::remove(path.c_str());
}

TEST(CalibrationFile, OtherVersionAndOtherFormatAreRefused) {
  const std::string path = temp_path("version.yaml");
  write_text(path,
             "%YAML:1.0\n---\nformat: rice-calibration\nversion: "
             "2\nmethod: uniform\n");
  EXPECT_NE(error_of(path).find("version 2"), std::string::npos) << error_of(path);
  write_text(path, "%YAML:1.0\n---\nformat: something-else\nversion: 1\n");
  EXPECT_NE(error_of(path).find("not a calibration file"), std::string::npos) << error_of(path);
  write_text(path,
             "%YAML:1.0\n---\nformat: rice-calibration\nversion: "
             "1\nmethod: prm\nimage_width: 10\n"
             "image_height: 10\nprm: { degree: 3, centre_px: [ 0, 0 ], "
             "scale_px: 1, x: [ 1, 2 ], y: [ 1, 2 ] }\n");
  EXPECT_NE(error_of(path).find("invalid prm model"), std::string::npos) << error_of(path);
  std::remove(path.c_str());
}

TEST(CalibrationFile, UnwritablePathIsNamed) {
  try {
    rice::write_calibration_file("/nonexistent-folder/x.yaml", rice::Calibration::uniform(12));
    FAIL() << "no exception";
  } catch (const rice::CalibrationFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.yaml"), std::string::npos);
  }
}

}  // namespace

// Hostile files (docs/robustness.md): values that would stall the stream or
// overflow an integer are refused, naming the file and the value.
TEST(CalibrationFile, BdmWithMoreInverseIterationsThanAnyLensNeedsIsRefused) {
  const std::string path = temp_path("iterations.yaml");
  write_text(path,
             "%YAML:1.0\n---\nformat: rice-calibration\nversion: 1\nmethod: bdm\nimage_width: 640\n"
             "image_height: 480\nbdm: { camera_matrix: !!opencv-matrix { rows: 3, cols: 3, dt: d, data: [ 640., 0., "
             "320., 0., 640., 240., 0., 0., 1. ] }, distortion: [ 0., 0., 0., 0., 0. ], plane_from_normalised: "
             "!!opencv-matrix { rows: 3, cols: 3, dt: d, data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ] }, "
             "inverse_iterations: 2000000000 }\n");
  const std::string m = error_of(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("inverse_iterations must be in [1, 1000]"), std::string::npos) << m;
  std::remove(path.c_str());
}

TEST(CalibrationFile, LatticeNodesBeyondAnyTargetAreRefused) {
  const std::string path = temp_path("nodes.yaml");
  const std::string head =
      "%YAML:1.0\n---\nformat: rice-calibration\nversion: 1\nmethod: lse\nimage_width: 640\nimage_height: 480\n"
      "lse: { pitch_mm: 2., kernel_size: 7, sigma: 2., interpolate: 1, nodes: !!opencv-matrix { rows: 4, cols: 10, "
      "dt: d, data: [ ";
  const std::string rest =
      ", 0., 24., 0., 0., 24., 1., 0., 349., 235., 2., 0., 24., 0., 0., 24., 0., 1., 325., 259., 0., 2., 24., 0., "
      "0., 24., 1., 1., 349., 259., 2., 2., 24., 0., 0., 24. ] } }\n";
  write_text(path, head + "1.0e300, 0., 325., 235., 0." + rest);
  std::string m = error_of(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("lattice column and row must be whole numbers"), std::string::npos) << m;
  write_text(path, head + "0., 0., 1.0e300, 235., 0." + rest);
  m = error_of(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("outside the frame"), std::string::npos) << m;
  write_text(path, head + "0., 0., 325., 235., 0." + rest);
  EXPECT_EQ(error_of(path), "(no error)") << "the same nodes within the frame";
  std::remove(path.c_str());
}
