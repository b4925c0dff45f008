#include "stats/band_edges.h"

#include <gtest/gtest.h>

using namespace rice;

TEST(BandEdges, ParsesAndFormats) {
  std::vector<double> e;
  std::string error;
  ASSERT_TRUE(parse_band_edges("0.25, 0.5,0.75", e, error)) << error;
  EXPECT_EQ(e, (std::vector<double>{0.25, 0.5, 0.75}));
  EXPECT_EQ(format_band_edges(e), "0.25,0.5,0.75");
}

TEST(BandEdges, RefusesNonsenseAndKeepsTheOldValue) {
  std::vector<double> e = {0.5};
  std::string error;
  EXPECT_FALSE(parse_band_edges("0.5,0.25", e, error));
  EXPECT_NE(error.find("increase"), std::string::npos);
  EXPECT_FALSE(parse_band_edges("a", e, error));
  EXPECT_FALSE(parse_band_edges("-1", e, error));
  EXPECT_EQ(e, (std::vector<double>{0.5}));
}

// Found by fuzz_band_edges (docs/robustness.md): %g's six digits wrote
// 5.00000001 as 5, so "5,5.00000001" came back as "5,5", which is refused.
TEST(BandEdges, FormatReadsBackAsTheSameEdges) {
  const std::vector<double> edges = {0.1, 5.0, 5.00000001, 31.0};
  std::vector<double> back;
  std::string error;
  ASSERT_TRUE(parse_band_edges(format_band_edges(edges), back, error)) << error << ": " << format_band_edges(edges);
  EXPECT_EQ(back, edges);
  EXPECT_EQ(format_band_edges({0.25, 0.5, 0.75}), "0.25,0.5,0.75") << "short numbers stay short";
}
