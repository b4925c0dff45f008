#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "segment/post_filters.h"

namespace {

using rice::extract_objects;
using rice::PostFilterParams;
using rice::SegmentedObject;
using rice::SegmentFlag;

cv::Mat blank(int width = 200, int height = 150) { return cv::Mat::zeros(height, width, CV_8UC1); }

void fill(cv::Mat& binary, cv::Rect rect) { cv::rectangle(binary, rect, cv::Scalar(255), cv::FILLED); }

TEST(ExtractObjects, FilledRectangleHasExactAreaBboxAndCentroid) {
  cv::Mat binary = blank();
  fill(binary, cv::Rect(10, 20, 30, 15));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  const SegmentedObject& o = objects[0];
  EXPECT_EQ(o.area_px, 30.0 * 15.0);
  EXPECT_EQ(o.bbox, cv::Rect(10, 20, 30, 15));
  // Centre of the pixel centres 10..39 and 20..34.
  EXPECT_DOUBLE_EQ(o.centroid_px.x, 24.5);
  EXPECT_DOUBLE_EQ(o.centroid_px.y, 27.0);
  EXPECT_FALSE(o.touches_edge);
  EXPECT_EQ(o.flag, SegmentFlag::kept);
  // The contour is the 8-connected outer boundary: 2 * (30 + 15) - 4 pixels.
  EXPECT_EQ(o.contour.size(), 86u);
}

TEST(ExtractObjects, LShapeHasExactAreaAndCentroid) {
  // A 20x4 bar (x 10..29, y 10..13) and a 4x16 leg below its left end (x 10..13, y 14..29).
  // Area 80 + 64 = 144; centroid ((80 * 19.5 + 64 * 11.5) / 144, (80 * 11.5 + 64 * 21.5) / 144).
  cv::Mat binary = blank();
  fill(binary, cv::Rect(10, 10, 20, 4));
  fill(binary, cv::Rect(10, 14, 4, 16));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 144.0);
  EXPECT_EQ(objects[0].bbox, cv::Rect(10, 10, 20, 20));
  EXPECT_NEAR(objects[0].centroid_px.x, (80 * 19.5 + 64 * 11.5) / 144.0, 1e-9);
  EXPECT_NEAR(objects[0].centroid_px.y, (80 * 11.5 + 64 * 21.5) / 144.0, 1e-9);
}

TEST(ExtractObjects, OnePixelThinShapesHaveExactArea) {
  // A plus of two one-pixel lines, 21 long each, sharing the centre: 41 px.
  // A one-pixel-wide U: two legs of 15 and a base of 11 sharing 2 corners: 39 px.
  cv::Mat binary = blank();
  cv::line(binary, {20, 30}, {40, 30}, cv::Scalar(255));
  cv::line(binary, {30, 20}, {30, 40}, cv::Scalar(255));
  cv::line(binary, {100, 20}, {100, 34}, cv::Scalar(255));
  cv::line(binary, {100, 34}, {110, 34}, cv::Scalar(255));
  cv::line(binary, {110, 34}, {110, 20}, cv::Scalar(255));
  ASSERT_EQ(cv::countNonZero(binary), 41 + 39);
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].area_px, 41.0);  // bbox top 20, left 20
  EXPECT_EQ(objects[1].area_px, 39.0);  // bbox top 20, left 100
  // The U's opening is background reachable from outside: not a hole.
}

TEST(ExtractObjects, RingHoleIsFilled) {
  // 40x30 rectangle with a 20x10 hole: the object's area is the outer 1200.
  cv::Mat binary = blank();
  fill(binary, cv::Rect(50, 40, 40, 30));
  binary(cv::Rect(60, 50, 20, 10)).setTo(0);
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 1200.0);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.x, 50 + 19.5);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.y, 40 + 14.5);
}

TEST(ExtractObjects, CircularRingIsFilledToTheDisc) {
  // A ring drawn with thickness: its filled area equals the filled disc drawn
  // with the same outer boundary.
  cv::Mat ring = blank();
  cv::circle(ring, {100, 75}, 30, cv::Scalar(255), 6);
  cv::Mat disc = ring.clone();
  cv::floodFill(disc, cv::Point(100, 75), cv::Scalar(255));
  const auto objects = extract_objects(ring, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, cv::countNonZero(disc));
  EXPECT_NEAR(objects[0].centroid_px.x, 100.0, 0.05);
  EXPECT_NEAR(objects[0].centroid_px.y, 75.0, 0.05);
}

TEST(ExtractObjects, IslandInsideAHoleBelongsToTheFilledObject) {
  // A 40x30 rectangle with a 20x10 hole holding a 4x4 island: one object of 1200 px.
  cv::Mat binary = blank();
  fill(binary, cv::Rect(50, 40, 40, 30));
  binary(cv::Rect(60, 50, 20, 10)).setTo(0);
  fill(binary, cv::Rect(68, 53, 4, 4));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 1200.0);
}

TEST(ExtractObjects, OtherObjectInsideTheBoundingBoxIsNotCounted) {
  // A U open at the top (outer 30x30, walls 5 px: 30*30 - 20*25 = 400 px)
  // with a separate 6x6 square inside its opening, inside the U's bbox.
  cv::Mat binary = blank();
  fill(binary, cv::Rect(20, 20, 30, 30));
  binary(cv::Rect(25, 20, 20, 25)).setTo(0);
  fill(binary, cv::Rect(32, 30, 6, 6));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].area_px, 400.0);  // bbox top 20
  EXPECT_EQ(objects[0].bbox, cv::Rect(20, 20, 30, 30));
  // U centroid: two 5x25 legs centred on x 22 and 47 and a 30x5 base centred on x 34.5, all at
  // y 32 (legs) and 47 (base): x = (125*22 + 125*47 + 150*34.5)/400, y = (250*32 + 150*47)/400.
  EXPECT_NEAR(objects[0].centroid_px.x, (125 * 22 + 125 * 47 + 150 * 34.5) / 400.0, 1e-9);
  EXPECT_NEAR(objects[0].centroid_px.y, (250 * 32 + 150 * 47) / 400.0, 1e-9);
  EXPECT_EQ(objects[1].area_px, 36.0);
  EXPECT_EQ(objects[1].bbox, cv::Rect(32, 30, 6, 6));
}

TEST(ExtractObjects, RandomPatternsMatchConnectedComponentsWithHolesFilled) {
  // Independent truth: fill the holes (background not 4-connected to the
  // outside), then label 8-connected components.
  cv::RNG rng(20240521);
  for (int trial = 0; trial < 300; ++trial) {
    const int width = 3 + rng.uniform(0, 60);
    const int height = 3 + rng.uniform(0, 45);
    cv::Mat noise(height, width, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    const cv::Mat binary = noise < static_cast<int>(rng.uniform(0.2, 0.7) * 256);
    cv::Mat padded;
    cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(), cv::Scalar(), 4);
    const cv::Mat filled = (padded != 128)(cv::Rect(1, 1, width, height));
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(filled, labels, stats, centroids, 8);

    const auto objects = extract_objects(binary, PostFilterParams{});
    ASSERT_EQ(static_cast<int>(objects.size()), count - 1) << "trial " << trial;
    for (const SegmentedObject& o : objects) {
      const int label = labels.at<int>(o.contour.front());
      ASSERT_GT(label, 0);
      EXPECT_EQ(o.area_px, stats.at<int>(label, cv::CC_STAT_AREA)) << "trial " << trial;
      EXPECT_EQ(o.bbox, cv::Rect(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                                 stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT)))
          << "trial " << trial;
      EXPECT_NEAR(o.centroid_px.x, centroids.at<double>(label, 0), 1e-9) << "trial " << trial;
      EXPECT_NEAR(o.centroid_px.y, centroids.at<double>(label, 1), 1e-9) << "trial " << trial;
    }
  }
}

// The objects a bordered frame gives, traced in place, against those of the
// same pixels as a plain image (and against cv::findContours's outer
// boundaries, point for point).
void expect_same_objects(const std::vector<SegmentedObject>& a, const std::vector<SegmentedObject>& b,
                         int trial) {
  ASSERT_EQ(a.size(), b.size()) << "trial " << trial;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].contour, b[i].contour) << "trial " << trial;
    EXPECT_EQ(a[i].area_px, b[i].area_px) << "trial " << trial;
    EXPECT_EQ(a[i].bbox, b[i].bbox) << "trial " << trial;
    EXPECT_EQ(a[i].centroid_px, b[i].centroid_px) << "trial " << trial;
    EXPECT_EQ(a[i].touches_edge, b[i].touches_edge) << "trial " << trial;
    EXPECT_EQ(a[i].flag, b[i].flag) << "trial " << trial;
  }
}

TEST(ExtractObjects, ABorderedFrameTracedInPlaceGivesTheSameObjects) {
  cv::RNG rng(7);
  rice::BorderedBinary bordered;
  for (int trial = 0; trial < 200; ++trial) {
    const int width = 1 + rng.uniform(0, 80), height = 1 + rng.uniform(0, 60);
    cv::Mat noise(height, width, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    const cv::Mat binary = noise < static_cast<int>(rng.uniform(0.2, 0.8) * 256);  // objects on every edge too
    const PostFilterParams params{3.0, 200.0};
    const auto plain = extract_objects(binary, params);
    cv::Mat& frame = bordered.frame(binary.size());  // the buffer kept while the size stays
    binary.copyTo(frame);
    expect_same_objects(extract_objects(bordered, params), plain, trial);
    // The outer boundaries are cv::findContours's.
    std::vector<rice::Contour> contours;
    cv::findContours(binary.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    ASSERT_EQ(contours.size(), plain.size()) << "trial " << trial;
    size_t matched = 0;
    for (const SegmentedObject& o : plain)
      matched += std::count(contours.begin(), contours.end(), o.contour) == 1;
    EXPECT_EQ(matched, plain.size()) << "trial " << trial;
  }
}

TEST(ExtractObjects, ABorderedFrameReplacedByAnotherImageIsCopiedIn) {
  rice::BorderedBinary bordered;
  cv::Mat& frame = bordered.frame(cv::Size(50, 40));
  cv::Mat other = blank(50, 40);
  fill(other, cv::Rect(0, 5, 20, 10));  // on the left edge
  fill(other, cv::Rect(30, 20, 10, 10));
  frame = other;  // a segmenter that assigns its own image
  expect_same_objects(extract_objects(bordered, PostFilterParams{}), extract_objects(other, PostFilterParams{}), 0);
  EXPECT_EQ(extract_objects(bordered, PostFilterParams{}).size(), 2u);  // traced again: the same objects
}

TEST(BorderedBinary, RefusesAnEmptySizeAndTracingBeforeAFrame) {
  rice::BorderedBinary bordered;
  EXPECT_THROW(bordered.traced(), std::logic_error);
  EXPECT_THROW(bordered.frame(cv::Size(0, 5)), std::invalid_argument);
  const cv::Mat& frame = bordered.frame(cv::Size(7, 3));
  EXPECT_EQ(frame.size(), cv::Size(7, 3));
  EXPECT_EQ(bordered.traced().size(), cv::Size(9, 5));
  EXPECT_EQ(cv::countNonZero(bordered.traced()), 0);
}

TEST(ExtractObjects, DustIsBelowTheDustArea) {
  // 99 px is dust, 100 px (not below 100) is kept.
  cv::Mat binary = blank();
  fill(binary, cv::Rect(10, 10, 9, 11));
  fill(binary, cv::Rect(50, 10, 10, 10));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].area_px, 99.0);
  EXPECT_EQ(objects[0].flag, SegmentFlag::dust);
  EXPECT_EQ(objects[1].area_px, 100.0);
  EXPECT_EQ(objects[1].flag, SegmentFlag::kept);
}

TEST(ExtractObjects, ClumpIsAboveTheClumpArea) {
  // 41 x 61 = 2501 px is a clump, 50 x 50 = 2500 px (not above 2500) is kept.
  cv::Mat binary = blank(300, 200);
  fill(binary, cv::Rect(10, 10, 41, 61));
  fill(binary, cv::Rect(100, 10, 50, 50));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].area_px, 2501.0);
  EXPECT_EQ(objects[0].flag, SegmentFlag::clump);
  EXPECT_EQ(objects[1].area_px, 2500.0);
  EXPECT_EQ(objects[1].flag, SegmentFlag::kept);
}

TEST(ExtractObjects, ObjectOnEachBorderIsEdgeAndKeepsItsBorderPixels) {
  // OpenCV 4 pads internally, so an object on the border is traced along it
  // with all its pixels (older versions ignored the outermost pixel ring).
  const cv::Rect on_border[] = {
      cv::Rect(0, 60, 12, 10),    // left
      cv::Rect(90, 0, 12, 10),    // top
      cv::Rect(188, 60, 12, 10),  // right (200 wide)
      cv::Rect(90, 140, 12, 10),  // bottom (150 high)
  };
  const char* names[] = {"left", "top", "right", "bottom"};
  for (int i = 0; i < 4; ++i) {
    cv::Mat binary = blank();
    fill(binary, on_border[i]);
    const auto objects = extract_objects(binary, PostFilterParams{});
    ASSERT_EQ(objects.size(), 1u) << names[i];
    EXPECT_TRUE(objects[0].touches_edge) << names[i];
    EXPECT_EQ(objects[0].flag, SegmentFlag::edge) << names[i];
    EXPECT_EQ(objects[0].area_px, 120.0) << names[i];
    EXPECT_EQ(objects[0].bbox, on_border[i]) << names[i];
  }
}

TEST(ExtractObjects, ObjectOnePixelFromTheBorderIsNotEdge) {
  cv::Mat binary = blank();
  fill(binary, cv::Rect(1, 1, 198, 148));
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_FALSE(objects[0].touches_edge);
  EXPECT_EQ(objects[0].flag, SegmentFlag::clump);
}

TEST(ExtractObjects, EdgeWinsOverClumpAndDust) {
  cv::Mat binary = blank(300, 200);
  fill(binary, cv::Rect(0, 10, 60, 60));  // 3600 px on the left border
  fill(binary, cv::Rect(297, 100, 3, 3)); // 9 px on the right border
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].flag, SegmentFlag::edge);
  EXPECT_EQ(objects[1].flag, SegmentFlag::edge);
}

TEST(ExtractObjects, DiagonalNeighboursAreOneObject) {
  // 8-connectivity: pixels touching only at a corner belong together.
  cv::Mat binary = blank();
  binary.at<uint8_t>(10, 10) = 255;
  binary.at<uint8_t>(11, 11) = 255;
  binary.at<uint8_t>(12, 12) = 255;
  binary.at<uint8_t>(11, 13) = 255;  // up-right of (12, 12)
  // A gap of one pixel separates.
  binary.at<uint8_t>(50, 50) = 255;
  binary.at<uint8_t>(50, 52) = 255;
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].area_px, 4.0);
  EXPECT_EQ(objects[0].bbox, cv::Rect(10, 10, 4, 3));
  EXPECT_EQ(objects[1].area_px, 1.0);
  EXPECT_EQ(objects[2].area_px, 1.0);
}

TEST(ExtractObjects, TouchingDiagonallyRectanglesAreOneObject) {
  cv::Mat binary = blank();
  fill(binary, cv::Rect(10, 10, 20, 20));  // ends at (29, 29)
  fill(binary, cv::Rect(30, 30, 20, 20));  // starts at (30, 30)
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 800.0);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.x, 29.5);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.y, 29.5);
}

TEST(ExtractObjects, OrderIsTopToBottomThenLeftToRight) {
  cv::Mat binary = blank();
  fill(binary, cv::Rect(150, 100, 5, 5));  // third row
  fill(binary, cv::Rect(100, 10, 5, 5));   // first row, right
  fill(binary, cv::Rect(20, 50, 5, 5));    // second row
  fill(binary, cv::Rect(10, 10, 5, 5));    // first row, left
  fill(binary, cv::Rect(60, 10, 5, 5));    // first row, middle
  const auto objects = extract_objects(binary, PostFilterParams{});
  const cv::Point expected[] = {{10, 10}, {60, 10}, {100, 10}, {20, 50}, {150, 100}};
  ASSERT_EQ(objects.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(objects[i].bbox.tl(), expected[i]) << i;
}

TEST(ExtractObjects, AnyNonZeroValueIsForeground) {
  cv::Mat binary = blank();
  binary(cv::Rect(10, 10, 5, 5)).setTo(1);
  binary(cv::Rect(12, 12, 5, 5)).setTo(200);
  const auto objects = extract_objects(binary, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 25.0 + 25.0 - 9.0);
}

TEST(ExtractObjects, OneByOneImages) {
  const cv::Mat on(1, 1, CV_8UC1, cv::Scalar(255));
  const auto objects = extract_objects(on, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 1.0);
  EXPECT_EQ(objects[0].bbox, cv::Rect(0, 0, 1, 1));
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.x, 0.0);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.y, 0.0);
  EXPECT_TRUE(objects[0].touches_edge);
  EXPECT_EQ(objects[0].flag, SegmentFlag::edge);
  EXPECT_TRUE(extract_objects(cv::Mat(1, 1, CV_8UC1, cv::Scalar(0)), PostFilterParams{}).empty());
}

TEST(ExtractObjects, AllForegroundIsOneEdgeObject) {
  const cv::Mat all(1024, 1360, CV_8UC1, cv::Scalar(255));
  const auto objects = extract_objects(all, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].area_px, 1360.0 * 1024.0);
  EXPECT_EQ(objects[0].bbox, cv::Rect(0, 0, 1360, 1024));
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.x, 679.5);
  EXPECT_DOUBLE_EQ(objects[0].centroid_px.y, 511.5);
  EXPECT_EQ(objects[0].flag, SegmentFlag::edge);
}

TEST(ExtractObjects, AllBackgroundHasNoObject) {
  EXPECT_TRUE(extract_objects(cv::Mat::zeros(1024, 1360, CV_8UC1), PostFilterParams{}).empty());
}

TEST(ExtractObjects, RoiViewGivesCoordinatesOfTheView) {
  cv::Mat big = cv::Mat::zeros(300, 400, CV_8UC1);
  fill(big, cv::Rect(110, 70, 30, 15));
  const cv::Mat view = big(cv::Rect(100, 50, 201, 150));
  ASSERT_FALSE(view.isContinuous());
  const auto objects = extract_objects(view, PostFilterParams{});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].bbox, cv::Rect(10, 20, 30, 15));
  EXPECT_EQ(objects[0].area_px, 450.0);
  for (const cv::Point& p : objects[0].contour) {
    EXPECT_TRUE(p.x >= 10 && p.x < 40 && p.y >= 20 && p.y < 35);
  }
}

TEST(ExtractObjects, CustomAreasApply) {
  PostFilterParams params;
  params.dust_area_px = 10.0;
  params.clump_area_px = 20.0;
  cv::Mat binary = blank();
  fill(binary, cv::Rect(10, 10, 3, 3));   // 9: dust
  fill(binary, cv::Rect(30, 10, 4, 4));   // 16: kept
  fill(binary, cv::Rect(50, 10, 5, 5));   // 25: clump
  const auto objects = extract_objects(binary, params);
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0].flag, SegmentFlag::dust);
  EXPECT_EQ(objects[1].flag, SegmentFlag::kept);
  EXPECT_EQ(objects[2].flag, SegmentFlag::clump);
}

TEST(ExtractObjects, RejectsInvalidInputNamingIt) {
  const cv::Mat binary = blank();
  PostFilterParams params;
  params.dust_area_px = -1.0;
  try {
    extract_objects(binary, params);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dust_area_px"), std::string::npos);
  }
  params = {};
  params.clump_area_px = 50.0;  // below the dust area
  try {
    extract_objects(binary, params);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clump_area_px"), std::string::npos);
  }
  EXPECT_THROW(extract_objects(cv::Mat(), PostFilterParams{}), std::invalid_argument);
  EXPECT_THROW(extract_objects(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), PostFilterParams{}),
               std::invalid_argument);
}

}  // namespace

// The limits in mm² mean the same area at any scale: the thesis's 100 px of
// dust at 12 px/mm (1/144 mm² per pixel), 44.4 px at 8 px/mm; 40 mm² of clump
// is 5,760 px at 12 px/mm, 2,560 px at 8 and 16,000 px at 20.
TEST(PostFilterAreas, LimitsInMm2ScaleWithThePixelArea) {
  const rice::PostFilterAreasMm2 areas;
  const PostFilterParams at12 = rice::post_filter_params_in_px(areas, 1.0 / 144.0);
  EXPECT_NEAR(at12.dust_area_px, 100.0, 1e-9);
  EXPECT_NEAR(at12.clump_area_px, 5760.0, 1e-9);
  const PostFilterParams at8 = rice::post_filter_params_in_px(areas, 1.0 / 64.0);
  EXPECT_NEAR(at8.dust_area_px, 100.0 * 64.0 / 144.0, 1e-9);
  EXPECT_NEAR(at8.clump_area_px, 2560.0, 1e-9);
  const PostFilterParams at20 = rice::post_filter_params_in_px(areas, 1.0 / 400.0);
  EXPECT_NEAR(at20.clump_area_px, 16000.0, 1e-9);
  EXPECT_THROW(rice::post_filter_params_in_px(areas, 0.0), std::invalid_argument);
  EXPECT_THROW(rice::post_filter_params_in_px(areas, std::nan("")), std::invalid_argument);
  rice::PostFilterAreasMm2 inverted;
  inverted.clump_area_mm2 = 0.1;  // below the dust limit
  EXPECT_THROW(rice::post_filter_params_in_px(inverted, 1.0 / 144.0), std::invalid_argument);
}
