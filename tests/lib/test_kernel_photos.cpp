#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "koklu_test_photos.h"
#include "sim/kernel_photos.h"
#include "core/math_constants.h"

namespace {

namespace fs = std::filesystem;
using rice::sim::extract_kernel;
using rice::sim::KernelPhotoError;
using rice::sim::load_kernel_photos;

using rice::kPi;

TEST(KernelPhotos, EllipsePhotoGivesItsAnalyticLengthWidthAndArea) {
  // Semi-axes 80 and 25 px: Feret length 2a = 160, width 2b = 50, area pi a b.
  for (double angle : {0.0, 30.0, 45.0, 117.0}) {
    std::string reason;
    const auto kernel = extract_kernel(ellipse_photo(80.0, 25.0, angle), {}, reason);
    ASSERT_TRUE(kernel) << reason;
    // Tolerance: the Otsu mask quantises the edge to pixels; its smoothed
    // outline is within a few tenths of a pixel of the ellipse.
    EXPECT_NEAR(kernel->truth.length_px, 160.0, 0.6) << angle;
    EXPECT_NEAR(kernel->truth.width_px, 50.0, 0.6) << angle;
    EXPECT_NEAR(kernel->truth.area_px, kPi * 80.0 * 25.0, 0.01 * kPi * 80.0 * 25.0) << angle;
    // Definition B (grey half contrast) agrees to well below a pixel.
    EXPECT_NEAR(kernel->half_contrast_length_px, 160.0, 0.3) << angle;
    const double axis = std::fmod(kernel->truth.angle_rad * 180.0 / kPi + 360.0, 180.0);
    EXPECT_NEAR(std::min(std::fabs(axis - angle), 180.0 - std::fabs(axis - angle)), 0.0, 1.0) << angle;
  }
}

TEST(KernelPhotos, ColourPhotoIsConvertedToGrey) {
  cv::Mat colour;
  cv::cvtColor(ellipse_photo(60.0, 20.0, 10.0), colour, cv::COLOR_GRAY2BGR);
  std::string reason;
  const auto kernel = extract_kernel(colour, {}, reason);
  ASSERT_TRUE(kernel) << reason;
  EXPECT_NEAR(kernel->truth.length_px, 120.0, 0.6);
  EXPECT_EQ(kernel->grey.type(), CV_8UC1);
}

TEST(KernelPhotos, PhotosWithoutOneWholeKernelAreSkippedWithTheReason) {
  std::string reason;
  EXPECT_FALSE(extract_kernel(cv::Mat(250, 250, CV_8UC1, cv::Scalar(10)), {}, reason));
  EXPECT_EQ(reason, "no kernel");
  EXPECT_FALSE(extract_kernel(ellipse_photo(80.0, 25.0, 0.0, 50.0, 125.0), {}, reason));  // reaches x = -30
  EXPECT_EQ(reason, "kernel touches the photo border");
  cv::Mat two = ellipse_photo(60.0, 20.0, 0.0, 125.0, 70.0);
  cv::max(two, ellipse_photo(60.0, 20.0, 0.0, 125.0, 180.0), two);
  EXPECT_FALSE(extract_kernel(two, {}, reason));
  EXPECT_EQ(reason, "more than one large object");
  // A small speck beside the kernel is dust, not a second object.
  cv::Mat speck = ellipse_photo(60.0, 20.0, 0.0);
  cv::circle(speck, {30, 30}, 3, cv::Scalar(200), cv::FILLED);
  EXPECT_TRUE(extract_kernel(speck, {}, reason));
}

TEST(KernelPhotos, RootFolderGivesOneVarietyPerSubFolder) {
  const auto set = load_kernel_photos(koklu_test_dir());
  const std::vector<std::string> expected = {"Arborio", "Basmati", "Ipsala", "Jasmine", "Karacadag"};
  EXPECT_EQ(set.varieties, expected);
  EXPECT_EQ(set.kernels.size(), 30u);  // 6 per variety, README.md left out
  EXPECT_TRUE(set.skipped.empty());
  for (const auto& k : set.kernels) {
    EXPECT_EQ(k.mask.size(), k.grey.size());
    EXPECT_GT(k.truth.length_px, k.truth.width_px) << k.file;
    EXPECT_GT(k.kernel_grey, k.background_grey + 50.0) << k.file;
  }
}

TEST(KernelPhotos, VarietyFolderGivesOneVariety) {
  const auto set = load_kernel_photos(koklu_test_dir() + "/Basmati");
  ASSERT_EQ(set.varieties.size(), 1u);
  EXPECT_EQ(set.varieties[0], "Basmati");
  EXPECT_EQ(set.kernels.size(), 6u);
}

// The truth's uncertainty: two reasonable outlines (A, the smoothed mask at
// the Otsu threshold; B, the grey iso-contour at half contrast) give Feret
// lengths within 0.05 mm at 26 px/mm on every test photo (1.3 px; on the
// full set the median difference is below 0.01 mm, docs/real-kernels.md).
TEST(KernelPhotos, TwoOutlineDefinitionsAgreeWithinTheStatedUncertainty) {
  const auto set = load_kernel_photos(koklu_test_dir());
  constexpr double kPhotoPixelsPerMm = 26.0;
  for (const auto& k : set.kernels) {
    EXPECT_NEAR(k.half_contrast_length_px / kPhotoPixelsPerMm, k.truth.length_px / kPhotoPixelsPerMm, 0.05)
        << k.file;
  }
}

TEST(KernelPhotos, UnreadableInputThrowsNamingIt) {
  const fs::path missing = fs::temp_directory_path() / "rice_no_such_kernel_folder";
  try {
    load_kernel_photos(missing.string());
    FAIL() << "no exception";
  } catch (const KernelPhotoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  const fs::path folder = fs::temp_directory_path() / ("rice_kernel_photos_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  try {
    load_kernel_photos(folder.string());  // empty
    FAIL() << "no exception";
  } catch (const KernelPhotoError& e) {
    EXPECT_NE(std::string(e.what()).find(folder.string()), std::string::npos) << e.what();
  }
  const fs::path bad = folder / "broken.png";
  {
    std::ofstream out(bad, std::ios::binary);
    out << "\x89PNG\r\n\x1a\n" << std::string(64, 'x');  // a PNG signature, then garbage
  }
  try {
    load_kernel_photos(folder.string());
    FAIL() << "no exception";
  } catch (const KernelPhotoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

}  // namespace
