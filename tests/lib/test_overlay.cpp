#include "draw/overlay.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace rice;

namespace {

// The 8-connected boundary of the square [x0, x1] x [y0, y1], clockwise.
Contour square(int x0, int y0, int x1, int y1) {
  Contour c;
  for (int x = x0; x <= x1; ++x) c.emplace_back(x, y0);
  for (int y = y0 + 1; y <= y1; ++y) c.emplace_back(x1, y);
  for (int x = x1 - 1; x >= x0; --x) c.emplace_back(x, y1);
  for (int y = y1 - 1; y > y0; --y) c.emplace_back(x0, y);
  return c;
}

cv::Vec4b px(const cv::Mat& m, int x, int y) { return m.at<cv::Vec4b>(y, x); }

cv::Mat grey_frame(int value, int width = 40, int height = 40) {
  return cv::Mat(height, width, CV_8UC1, cv::Scalar(value));
}

OverlayStyle no_legend() {
  OverlayStyle s;
  s.legend = false;
  s.line_width_px = 1;
  return s;
}

}  // namespace

TEST(Overlay, Grey8BackgroundFillsTheThreeColourBytesAndThePaddingByte) {
  cv::Mat out(40, 40, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  render_grey_background(grey_frame(100), out, OverlayChannelOrder::bgrx);
  EXPECT_EQ(px(out, 7, 31), cv::Vec4b(100, 100, 100, 255));
}

TEST(Overlay, BackgroundHonoursTheOutputStrideAndLeavesThePaddingAlone) {
  // A 13-pixel-wide view into a 20-pixel-wide image: rows are 80 bytes apart.
  cv::Mat big(10, 20, CV_8UC4, cv::Scalar(1, 2, 3, 4));
  cv::Mat view = big(cv::Rect(0, 0, 13, 10));
  render_grey_background(grey_frame(50, 13, 10), view, OverlayChannelOrder::rgbx);
  EXPECT_EQ(px(big, 12, 9), cv::Vec4b(50, 50, 50, 255));
  EXPECT_EQ(px(big, 13, 9), cv::Vec4b(1, 2, 3, 4));
  EXPECT_EQ(view.data, big.data);
}

TEST(Overlay, Grey16BackgroundMapsTheSignificantRangeOntoEightBits) {
  cv::Mat grey(1, 3, CV_16UC1);
  grey.at<uint16_t>(0, 0) = 0;
  grey.at<uint16_t>(0, 1) = 2048;  // 2048 * 255 / 4095 = 127.53
  grey.at<uint16_t>(0, 2) = 4095;
  cv::Mat out(1, 3, CV_8UC4);
  render_grey_background(grey, out, OverlayChannelOrder::bgrx, 12);
  EXPECT_EQ(px(out, 0, 0)[0], 0);
  EXPECT_EQ(px(out, 1, 0)[0], 128);
  EXPECT_EQ(px(out, 2, 0)[0], 255);
  grey.at<uint16_t>(0, 1) = 25700;  // 100 * 257: grey 100 in 16 bits
  render_grey_background(grey, out, OverlayChannelOrder::bgrx, 16);
  EXPECT_EQ(px(out, 1, 0)[0], 100);
}

TEST(Overlay, TintsTheObjectAndOutlinesItInItsColourInEitherByteOrder) {
  const Contour c = square(10, 10, 19, 19);
  OverlayObject o;
  o.category = OverlayCategory::broken;  // default colour (255, 140, 0)
  o.contour = c;
  for (OverlayChannelOrder order : {OverlayChannelOrder::bgrx, OverlayChannelOrder::rgbx}) {
    cv::Mat out(40, 40, CV_8UC4);
    render_grey_background(grey_frame(200), out, order);
    draw_overlay(out, order, {o}, OverlayLegend{}, no_legend());
    // Inside: each byte is 200 * colour / 255: (200, 110, 0); 140 * 200 / 255 = 109.8.
    const cv::Vec4b inside =
        order == OverlayChannelOrder::bgrx ? cv::Vec4b(0, 110, 200, 255) : cv::Vec4b(200, 110, 0, 255);
    EXPECT_EQ(px(out, 15, 15), inside);
    // The boundary carries the colour itself.
    const cv::Vec4b outline =
        order == OverlayChannelOrder::bgrx ? cv::Vec4b(0, 140, 255, 255) : cv::Vec4b(255, 140, 0, 255);
    EXPECT_EQ(px(out, 10, 15), outline);
    EXPECT_EQ(px(out, 19, 19), outline);
    // Outside: untouched.
    EXPECT_EQ(px(out, 9, 15), cv::Vec4b(200, 200, 200, 255));
    EXPECT_EQ(px(out, 30, 30), cv::Vec4b(200, 200, 200, 255));
  }
}

TEST(Overlay, DrawsTheLengthLineInItsColour) {
  const Contour c = square(10, 10, 19, 19);
  OverlayObject o;
  o.category = OverlayCategory::head;
  o.contour = c;
  o.has_length_line = true;
  o.length_from = {12.2, 15.4};  // nearest pixels (12, 15) and (17, 15)
  o.length_to = {16.6, 14.6};
  OverlayStyle style = no_legend();
  style.length_line = overlay_colour_from_rgb(0x123456);
  cv::Mat out(40, 40, CV_8UC4);
  render_grey_background(grey_frame(200), out, OverlayChannelOrder::rgbx);
  draw_overlay(out, OverlayChannelOrder::rgbx, {o}, OverlayLegend{}, style);
  for (int x = 12; x <= 17; ++x) EXPECT_EQ(px(out, x, 15), cv::Vec4b(0x12, 0x34, 0x56, 255)) << x;
  // Beyond the end of the line: the head tint, 200 * (40, 220, 40) / 255.
  EXPECT_EQ(px(out, 18, 15), cv::Vec4b(31, 173, 31, 255));
  EXPECT_EQ(px(out, 15, 16), cv::Vec4b(31, 173, 31, 255));
}

TEST(Overlay, ColoursAreProperties) {
  const Contour c = square(10, 10, 19, 19);
  OverlayObject o;
  o.category = OverlayCategory::touching;
  o.contour = c;
  OverlayStyle style = no_legend();
  style.colours[static_cast<int>(OverlayCategory::touching)] = overlay_colour_from_rgb(0xff00ff);
  style.fill = false;
  cv::Mat out(40, 40, CV_8UC4);
  render_grey_background(grey_frame(200), out, OverlayChannelOrder::bgrx);
  draw_overlay(out, OverlayChannelOrder::bgrx, {o}, OverlayLegend{}, style);
  EXPECT_EQ(px(out, 10, 12), cv::Vec4b(255, 0, 255, 255));
  EXPECT_EQ(px(out, 15, 15), cv::Vec4b(200, 200, 200, 255));  // fill off: inside untouched
}

TEST(Overlay, LineWidthWidensTheOutline) {
  const Contour c = square(10, 10, 29, 29);
  OverlayObject o;
  o.category = OverlayCategory::clump;
  o.contour = c;
  OverlayStyle style = no_legend();
  style.fill = false;
  style.line_width_px = 5;  // two pixels either side of the boundary
  cv::Mat out(40, 40, CV_8UC4);
  render_grey_background(grey_frame(200), out, OverlayChannelOrder::rgbx);
  draw_overlay(out, OverlayChannelOrder::rgbx, {o}, OverlayLegend{}, style);
  EXPECT_EQ(px(out, 12, 20), cv::Vec4b(30, 30, 200, 255));
  EXPECT_EQ(px(out, 8, 20), cv::Vec4b(30, 30, 200, 255));
  EXPECT_EQ(px(out, 15, 20), cv::Vec4b(200, 200, 200, 255));
}

TEST(Overlay, LegendLinesCarryTheReportedFigures) {
  OverlayLegend legend;
  legend.kernels_in_progress = 523;
  auto lines = overlay_legend_lines(legend);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "no batch reported yet");
  EXPECT_EQ(lines[1], "next batch: 523 kernels so far");
  legend.has_batch = true;
  legend.batch = 3;
  legend.kernels = 2000;
  legend.broken_pct = 12.4;
  legend.ci95_half_width = 1.34;
  lines = overlay_legend_lines(legend);
  EXPECT_EQ(lines[0], "batch 3: 12.40 % broken +/- 1.34 (2000 kernels)");
  legend.partial = true;
  EXPECT_EQ(overlay_legend_lines(legend)[0], "batch 3 (partial): 12.40 % broken +/- 1.34 (2000 kernels)");
  // The batch's warnings, on a line of their own, before the batch in progress.
  EXPECT_EQ(overlay_legend_lines(legend).size(), 2u);
  legend.warnings = "mixed_lot, few_singles";
  lines = overlay_legend_lines(legend);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "warnings: mixed_lot, few_singles");
  EXPECT_EQ(lines[2], "next batch: 523 kernels so far");
}

TEST(Overlay, LegendDarkensTheTopLeftCornerOnly) {
  cv::Mat out(1024, 1360, CV_8UC4);
  render_grey_background(grey_frame(200, 1360, 1024), out, OverlayChannelOrder::bgrx);
  OverlayStyle style;
  draw_overlay(out, OverlayChannelOrder::bgrx, {}, OverlayLegend{}, style);
  // 200 * 90 / 255 = 70.6 behind the text; the padding byte stays 255.
  EXPECT_EQ(px(out, 2, 2), cv::Vec4b(71, 71, 71, 255));
  EXPECT_EQ(px(out, 1300, 1000), cv::Vec4b(200, 200, 200, 255));
  EXPECT_EQ(px(out, 1300, 2), cv::Vec4b(200, 200, 200, 255));
}

TEST(Overlay, CategoryFollowsStatusThenClass) {
  EXPECT_EQ(overlay_category(ObjectStatus::single, GrainClass::head), OverlayCategory::head);
  EXPECT_EQ(overlay_category(ObjectStatus::single, GrainClass::broken), OverlayCategory::broken);
  EXPECT_EQ(overlay_category(ObjectStatus::single, GrainClass::unknown), OverlayCategory::single);
  EXPECT_EQ(overlay_category(ObjectStatus::touching, GrainClass::broken), OverlayCategory::touching);
  EXPECT_EQ(overlay_category(ObjectStatus::clump, GrainClass::unknown), OverlayCategory::clump);
  EXPECT_EQ(overlay_category(ObjectStatus::edge, GrainClass::unknown), OverlayCategory::edge);
  EXPECT_EQ(overlay_category(ObjectStatus::dust, GrainClass::unknown), OverlayCategory::dust);
  EXPECT_EQ(overlay_category(ObjectStatus::unknown, GrainClass::unknown), OverlayCategory::unknown);
}

TEST(Overlay, ColourFromRgb) {
  const OverlayColour c = overlay_colour_from_rgb(0x123456);
  EXPECT_EQ(c.r, 0x12);
  EXPECT_EQ(c.g, 0x34);
  EXPECT_EQ(c.b, 0x56);
}

TEST(Overlay, RefusesWrongImagesAndLineWidths) {
  cv::Mat bgr(10, 10, CV_8UC3);
  EXPECT_THROW(draw_overlay(bgr, OverlayChannelOrder::bgrx, {}, OverlayLegend{}, OverlayStyle{}),
               std::invalid_argument);
  cv::Mat out(10, 10, CV_8UC4);
  OverlayStyle style;
  style.line_width_px = 0;
  EXPECT_THROW(draw_overlay(out, OverlayChannelOrder::bgrx, {}, OverlayLegend{}, style), std::invalid_argument);
  EXPECT_THROW(render_grey_background(grey_frame(1, 11, 10), out, OverlayChannelOrder::bgrx), std::invalid_argument);
  EXPECT_THROW(render_grey_background(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), out, OverlayChannelOrder::bgrx, 8),
               std::invalid_argument);
  EXPECT_THROW(render_grey_background(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0)), out, OverlayChannelOrder::bgrx),
               std::invalid_argument);
}
