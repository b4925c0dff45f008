#include "io/thumbnail_folder.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "analytic_shapes.h"

using namespace rice;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/rice-thumbs-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

Contour kernel_contour() {
  return rice_test_shapes::outer_contour(rice_test_shapes::ellipse_mask(cv::Size(200, 150), 120.3, 70.6, 39.6, 12.1, 25));
}
}  // namespace

TEST(ThumbnailFolder, MaskIsThePaddedFilledRegion) {
  const Contour c = kernel_contour();
  const cv::Rect box = cv::boundingRect(c);
  const cv::Mat mask = thumbnail_mask(c);
  EXPECT_EQ(mask.cols, box.width + 2 * kThumbnailPadding);
  EXPECT_EQ(mask.rows, box.height + 2 * kThumbnailPadding);
  // The padding is background all round.
  EXPECT_EQ(cv::countNonZero(mask.row(0)) + cv::countNonZero(mask.row(mask.rows - 1)), 0);
  // Every value is 0 or 255.
  EXPECT_EQ(cv::countNonZero(mask == 0) + cv::countNonZero(mask == 255), mask.rows * mask.cols);
}

TEST(ThumbnailFolder, WriteThenReadGivesLabelFrameIdAndTheSameContour) {
  TempDir dir;
  const Contour c = kernel_contour();
  const std::string path = write_thumbnail(dir.path.string(), "single", 12, 3, thumbnail_mask(c));
  EXPECT_EQ(path, (dir.path / "single" / "f000012_o0003.png").string());
  write_thumbnail(dir.path.string(), "touching", 7, 41, thumbnail_mask(c));
  write_thumbnail(dir.path.string(), "single", 2, 9, thumbnail_mask(c));
  std::ofstream(dir.path / "single" / "notes.txt") << "not a thumbnail";

  std::vector<std::string> skipped;
  const std::vector<LabelledThumbnail> all = read_thumbnail_folder(dir.path.string(), &skipped);
  ASSERT_EQ(all.size(), 3u);
  // Sorted by label, frame, id.
  EXPECT_EQ(all[0].label, "single");
  EXPECT_EQ(all[0].frame, 2u);
  EXPECT_EQ(all[0].id, 9u);
  EXPECT_EQ(all[1].frame, 12u);
  EXPECT_EQ(all[1].id, 3u);
  EXPECT_EQ(all[2].label, "touching");
  EXPECT_EQ(all[2].id, 41u);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_NE(skipped[0].find("notes.txt"), std::string::npos);

  // The contour traced again is the original one, moved to the mask's frame.
  const Contour again = thumbnail_contour(all[1].mask);
  const cv::Point shift = cv::boundingRect(c).tl() - cv::Point(kThumbnailPadding, kThumbnailPadding);
  ASSERT_EQ(again.size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) EXPECT_EQ(again[i] + shift, c[i]) << i;
}

TEST(ThumbnailFolder, MovingAFileChangesItsLabel) {
  TempDir dir;
  const std::string path = write_thumbnail(dir.path.string(), "single", 1, 1, thumbnail_mask(kernel_contour()));
  fs::create_directories(dir.path / "broken");
  fs::rename(path, dir.path / "broken" / "f000001_o0001.png");
  const auto all = read_thumbnail_folder(dir.path.string());
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].label, "broken");
}

TEST(ThumbnailFolder, ErrorsNameThePath) {
  try {
    read_thumbnail_folder("/nonexistent/rice-thumbs");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rice-thumbs"), std::string::npos);
  }
  TempDir dir;
  const fs::path file = dir.path / "plain-file";
  std::ofstream(file) << "x";
  try {
    write_thumbnail(file.string(), "single", 0, 0, thumbnail_mask(kernel_contour()));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_thumbnail(dir.path.string(), "a/b", 0, 0, thumbnail_mask(kernel_contour())),
               std::invalid_argument);
  EXPECT_THROW(thumbnail_mask(Contour{}), std::invalid_argument);
}
