#include "eval/feature_csv.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

using namespace rice;

namespace {
std::string file(const char* name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::string& path) {
  try {
    read_feature_csv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FeatureCsv, ReadsLabelsAndValuesSkippingHeaderAndComments) {
  const auto csv = read_feature_csv(file("a.csv", "# comment\nclass,x,y\nhead, 1.5,2\n\nbroken,-3e-1,4\n"));
  EXPECT_EQ(csv.labels, (std::vector<std::string>{"head", "broken"}));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(csv.rows[1][0], -0.3);
  EXPECT_DOUBLE_EQ(csv.rows[0][1], 2.0);
}

TEST(FeatureCsv, ErrorsNameTheFileAndLine) {
  const std::string bad = file("bad.csv", "a,1\nb,x\n");
  EXPECT_NE(error_of(bad).find("bad.csv' line 2"), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of(file("ragged.csv", "a,1,2\nb,3\n")).find("line 2"), std::string::npos);
  EXPECT_NE(error_of(file("nan.csv", "a,1\nb,nan\n")).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of(file("empty.csv", "# nothing\n")).find("no data rows"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent.csv").find("cannot be opened"), std::string::npos);
}

TEST(FeatureCsv, SpacesShareClassIndicesInOrderOfAppearance) {
  const auto a = read_feature_csv(file("s1.csv", "setosa,1\nvirginica,2\nsetosa,3\n"));
  const auto b = read_feature_csv(file("s2.csv", "setosa,1,1\nvirginica,2,2\nsetosa,3,3\n"));
  std::vector<std::string> names;
  const auto spaces = labelled_feature_spaces({a, b}, &names);
  EXPECT_EQ(names, (std::vector<std::string>{"setosa", "virginica"}));
  EXPECT_EQ(spaces[1].labels, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(spaces[1].dim, 2);
  const auto c = read_feature_csv(file("s3.csv", "virginica,1\nvirginica,2\nsetosa,3\n"));
  EXPECT_THROW(labelled_feature_spaces({a, c}, nullptr), std::runtime_error);
}
