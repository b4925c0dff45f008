#include "io/checked_file_node.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/calibration_file.h"
#include "classify/shape_model_file.h"
#include "stats/mass_model.h"
#include "stats/visibility_model.h"

using namespace rice;

namespace {

cv::Mat read(const std::string& yaml) {
  cv::FileStorage fs("%YAML:1.0\n---\n" + yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  return read_checked_matrix(fs["m"], "m");
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CheckedFileNode, ReadsAMatrixWhoseHeaderMatchesItsValues) {
  const cv::Mat m = read("m: !!opencv-matrix\n  rows: 2\n  cols: 3\n  dt: d\n  data: [ 1., 2., 3., 4., 5., 6. ]\n");
  ASSERT_EQ(m.rows, 2);
  ASSERT_EQ(m.cols, 3);
  EXPECT_EQ(m.type(), CV_64F);
  EXPECT_DOUBLE_EQ(m.at<double>(1, 2), 6.0);
  const cv::Mat c = read("m: !!opencv-matrix\n  rows: 1\n  cols: 2\n  dt: \"3f\"\n  data: [ 1, 2, 3, 4, 5, 6 ]\n");
  EXPECT_EQ(c.type(), CV_32FC3);
  EXPECT_TRUE(read("other: 1\n").empty()) << "an absent node is an empty matrix";
}

// Found by fuzz_shape_model_file: OpenCV allocated rows x cols from the
// header before reading the values (32 GB for rows: 2147483647).
TEST(CheckedFileNode, AHeaderThatDeclaresMoreValuesThanItHoldsIsRefused) {
  const std::string e = error_of("m: !!opencv-matrix\n  rows: 2147483647\n  cols: 4\n  dt: f\n  data: [ 1, 2, 3, 4 ]\n");
  EXPECT_NE(e.find("'m' declares 2147483647 x 4 x 1 values but holds 4"), std::string::npos) << e;
  EXPECT_NE(error_of("m: !!opencv-matrix\n  rows: -1\n  cols: 4\n  dt: f\n  data: [ 1 ]\n").find("negative"),
            std::string::npos);
  EXPECT_NE(error_of("m: [ 1, 2 ]\n").find("'m' is not a matrix"), std::string::npos);
}

namespace {
// A file holding text, removed at the end of the test.
struct TextFile {
  std::string path;
  explicit TextFile(const std::string& text) {
    char tmpl[] = "/tmp/rice-yaml-XXXXXX";
    const int fd = mkstemp(tmpl);
    close(fd);
    path = tmpl;
    std::ofstream(path) << text;
  }
  ~TextFile() { std::remove(path.c_str()); }
};
// What fuzz_mass_model found: OpenCV 4.6's parser never returns on it.
const char* kParserLoop = "%YAML:1.0\n---   a: 1.8065\n   b: -2.2819\n";
}  // namespace

TEST(YamlTextProblem, ContentAfterTheDocumentMarkerIsNamedWithItsLine) {
  TextFile loop(kParserLoop);
  EXPECT_EQ(yaml_text_problem(loop.path),
            "line 2: content after the document marker '---' (put it on the next line)");
  TextFile fine("%YAML:1.0\n---\na: 1.8\n--- # another document\n");
  EXPECT_EQ(yaml_text_problem(fine.path), "");
  EXPECT_EQ(yaml_text_problem("/nonexistent/file.yaml"), "");  // the caller's open reports it
}

// Every reader of a file the chain did not write checks it first: without
// the check these calls never return (the test's timeout fails it).
TEST(YamlTextProblem, EveryModelReaderRefusesTheParserLoopNamingTheFile) {
  TextFile loop(kParserLoop);
  for (const auto& read_file : std::vector<std::function<void()>>{
           [&] { load_mass_model(loop.path); }, [&] { load_visibility_model(loop.path); },
           [&] { load_shape_model(loop.path); }, [&] { read_calibration_file(loop.path); }}) {
    try {
      read_file();
      ADD_FAILURE() << "accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(loop.path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("document marker"), std::string::npos) << e.what();
    }
  }
}
