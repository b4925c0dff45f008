#include "classify/shape_model_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "shape_test_kernels.h"

using namespace rice;
using shape_test::kernel_outline;

namespace {

ShapeModel small_model() {
  const std::vector<ShapeFeatureSpec> features = {{ShapeFeature::ccdc, 8}, {ShapeFeature::ch, 6}};
  std::vector<LabelledVectors> spaces(2);
  for (int i = 0; i < 12; ++i) {
    const auto outline = kernel_outline(3.0 + 0.05 * i, 1.0, i % 2 ? 2.0 : 0.4, 0.3 * i);
    for (size_t f = 0; f < 2; ++f) spaces[f].add(compute_shape_feature(outline, features[f]), i % 2);
  }
  KnnModelParams p;
  p.k = 3;
  return train_shape_model({"broken", "head"}, "broken", features, spaces, p);
}

std::string temp_path(const char* name) { return ::testing::TempDir() + "/" + name; }

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string load_error(const std::string& path) {
  try {
    load_shape_model(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ShapeModelFile, RoundTripGivesTheSamePosteriors) {
  for (const char* name : {"model.yml", "model.yml.gz", "model.json"}) {
    const ShapeModel m = small_model();
    const std::string path = temp_path(name);
    save_shape_model(path, m);
    const ShapeModel back = load_shape_model(path);
    EXPECT_EQ(back.class_names, m.class_names);
    EXPECT_EQ(back.features.size(), 2u);
    EXPECT_EQ(back.features[1].feature, ShapeFeature::ch);
    EXPECT_EQ(back.features[1].size, 6);
    EXPECT_EQ(back.k(), 3);
    const auto outline = kernel_outline(3.1, 1.1, 0.5, 1.0);
    for (KnnEstimator e : all_knn_estimators())
      EXPECT_NEAR(shape_posterior(back, outline, e)[0], shape_posterior(m, outline, e)[0], 1e-12) << name << " "
                                                                                                 << to_string(e);
    std::remove(path.c_str());
  }
}

TEST(ShapeModelFile, MissingFileIsNamed) {
  const std::string e = load_error("/nonexistent/model.yml");
  EXPECT_NE(e.find("/nonexistent/model.yml"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

TEST(ShapeModelFile, WrongVersionIsRefused) {
  const std::string path = temp_path("v2.yml");
  save_shape_model(path, small_model());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("version: 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "version: 2");
  write(path, text);
  const std::string e = load_error(path);
  EXPECT_NE(e.find("version 2"), std::string::npos) << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
  std::remove(path.c_str());
}

TEST(ShapeModelFile, CorruptOrForeignFilesAreRefused) {
  const std::string garbage = temp_path("garbage.yml");
  write(garbage, "%YAML:1.0\n---\nformat: [1, 2\n");
  EXPECT_NE(load_error(garbage).find(garbage), std::string::npos);
  const std::string foreign = temp_path("foreign.yml");
  write(foreign, "%YAML:1.0\n---\nformat: \"something-else\"\nversion: 1\n");
  EXPECT_NE(load_error(foreign).find("not a rice shape model"), std::string::npos) << load_error(foreign);
  // A truncated table: inconsistent.
  const std::string cut = temp_path("cut.yml");
  save_shape_model(cut, small_model());
  std::ifstream in(cut);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("confmat_rank_votingsplit");
  ASSERT_NE(at, std::string::npos);
  write(cut, text.substr(0, at));
  EXPECT_NE(load_error(cut), "");
  for (const auto& p : {garbage, foreign, cut}) std::remove(p.c_str());
}

// Hostile files (docs/robustness.md): a NaN among the training vectors would
// break the ordering the neighbour search sorts by (std::sort with an order
// that is not one may read outside the array).
TEST(ShapeModelFile, ANonFiniteTrainingValueIsRefused) {
  const std::string path = temp_path("nan.yml");
  save_shape_model(path, small_model());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t vectors = text.find("vectors:");
  ASSERT_NE(vectors, std::string::npos);
  const size_t data = text.find("data: [ ", vectors);
  ASSERT_NE(data, std::string::npos);
  const size_t first = data + 8, comma = text.find(',', first);
  text.replace(first, comma - first, ".Nan");  // as OpenCV writes a NaN
  write(path, text);
  const std::string e = load_error(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
  std::remove(path.c_str());
}

// Found by fuzz_shape_model_file: a vectors header of 2147483647 rows made
// OpenCV allocate 32 GB before it found the values missing.
TEST(ShapeModelFile, AMatrixHeaderLargerThanItsValuesIsRefused) {
  const std::string path = temp_path("huge.yml");
  save_shape_model(path, small_model());
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t rows = text.find("rows: 12");
  ASSERT_NE(rows, std::string::npos);
  text.replace(rows, 8, "rows: 2147483647");
  write(path, text);
  const std::string e = load_error(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("'vectors' declares 2147483647 x 8 x 1 values but holds 96"), std::string::npos) << e;
  std::remove(path.c_str());
}

// Found by fuzz_shape_model_file: as for the mass model, a key that is only a
// colon made OpenCV's parser throw std::length_error, which named no file.
TEST(ShapeModelFile, AKeyOpenCVCannotParseIsAnErrorNamingTheFile) {
  const std::string path = temp_path("broken_key.yml");
  write(path, "%YAML:1.0\n---\nformat: rice-shape-model\nversion: 1\nfeatures:\n   a: 1\n   : 2\n   b: 3\n");
  const std::string e = load_error(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("is corrupt"), std::string::npos) << e;
  std::remove(path.c_str());
}
