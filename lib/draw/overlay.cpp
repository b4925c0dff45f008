#include "overlay.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "../length/principal_axis.h"

namespace rice {

namespace {

cv::Scalar to_scalar(OverlayColour c, OverlayChannelOrder order) {
  return order == OverlayChannelOrder::bgrx ? cv::Scalar(c.b, c.g, c.r, 255) : cv::Scalar(c.r, c.g, c.b, 255);
}

void check_output(const cv::Mat& out, const char* function) {
  if (out.empty() || out.type() != CV_8UC4)
    throw std::invalid_argument(std::string(function) +
                                ": the output image must be a non-empty CV_8UC4 (BGRx or "
                                "RGBx) image");
}

// Tints the object's pixels: each byte times the colour's, over 255, so the
// kernel's texture stays visible under its colour.
void tint_region(cv::Mat& out, ContourView contour, const cv::Scalar& colour) {
  cv::Point origin;
  const cv::Mat mask = fill_contour_region(contour, 0, &origin);
  const cv::Rect where = cv::Rect(origin, mask.size()) & cv::Rect(0, 0, out.cols, out.rows);
  if (where.area() == 0) return;
  cv::Mat roi = out(where);
  const cv::Mat roi_mask = mask(cv::Rect(where.tl() - origin, where.size()));
  cv::Mat tinted;
  cv::multiply(roi, colour, tinted, 1.0 / 255.0);
  tinted.copyTo(roi, roi_mask);
}

void draw_outline(cv::Mat& out, ContourView contour, const cv::Scalar& colour, int width) {
  const cv::Point* points = contour.points;
  const int n = static_cast<int>(contour.size);
  cv::polylines(out, &points, &n, 1, true, colour, width, cv::LINE_8);
}

void draw_legend(cv::Mat& out, OverlayChannelOrder order, const OverlayLegend& legend, const OverlayStyle& style) {
  // Text scaled with the frame: 0.6 of Hershey simplex at 1024 rows.
  const double scale = std::max(0.35, 0.6 * out.rows / 1024.0);
  const int thickness = out.rows >= 600 ? 2 : 1;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  int baseline = 0;
  const int line_height = cv::getTextSize("Ag", font, scale, thickness, &baseline).height + baseline + 6;
  const std::vector<std::string> lines = overlay_legend_lines(legend);
  static const OverlayCategory keyed[] = {OverlayCategory::head, OverlayCategory::broken, OverlayCategory::touching,
                                          OverlayCategory::clump, OverlayCategory::edge};
  int width = 0;
  for (const auto& l : lines) width = std::max(width, cv::getTextSize(l, font, scale, thickness, &baseline).width);
  const int swatch = line_height - 6;
  int key_width = 0;
  for (OverlayCategory c : keyed)
    key_width += swatch + 4 + cv::getTextSize(to_string(c), font, scale, thickness, &baseline).width + 12;
  width = std::max(width, key_width);
  const int pad = 8;
  const cv::Rect box = cv::Rect(0, 0, width + 2 * pad, static_cast<int>(lines.size() + 1) * line_height + 2 * pad) &
                       cv::Rect(0, 0, out.cols, out.rows);
  cv::Mat roi = out(box);
  cv::multiply(roi, cv::Scalar(90, 90, 90, 255), roi, 1.0 / 255.0);  // darken behind the text, keep the padding byte
  const cv::Scalar text_colour(255, 255, 255, 255);
  int y = pad + line_height - baseline - 3;
  for (const auto& l : lines) {
    cv::putText(out, l, cv::Point(pad, y), font, scale, text_colour, thickness, cv::LINE_AA);
    y += line_height;
  }
  int x = pad;
  for (OverlayCategory c : keyed) {
    const cv::Scalar colour = to_scalar(style.colours[static_cast<int>(c)], order);
    cv::rectangle(out, cv::Rect(x, y - swatch + 2, swatch, swatch), colour, cv::FILLED);
    x += swatch + 4;
    cv::putText(out, to_string(c), cv::Point(x, y), font, scale, text_colour, thickness, cv::LINE_AA);
    x += cv::getTextSize(to_string(c), font, scale, thickness, &baseline).width + 12;
  }
}

}  // namespace

const char* to_string(OverlayCategory category) {
  switch (category) {
    case OverlayCategory::head:
      return "head";
    case OverlayCategory::broken:
      return "broken";
    case OverlayCategory::single:
      return "single";
    case OverlayCategory::touching:
      return "touching";
    case OverlayCategory::clump:
      return "clump";
    case OverlayCategory::edge:
      return "edge";
    case OverlayCategory::dust:
      return "dust";
    case OverlayCategory::unknown:
      return "unknown";
  }
  return "unknown";
}

OverlayCategory overlay_category(ObjectStatus status, GrainClass grain_class) {
  switch (status) {
    case ObjectStatus::single:
      if (grain_class == GrainClass::head) return OverlayCategory::head;
      if (grain_class == GrainClass::broken) return OverlayCategory::broken;
      return OverlayCategory::single;
    case ObjectStatus::touching:
      return OverlayCategory::touching;
    case ObjectStatus::clump:
      return OverlayCategory::clump;
    case ObjectStatus::edge:
      return OverlayCategory::edge;
    case ObjectStatus::dust:
      return OverlayCategory::dust;
    case ObjectStatus::unknown:
      return OverlayCategory::unknown;
  }
  return OverlayCategory::unknown;
}

OverlayColour overlay_colour_from_rgb(uint32_t rgb) {
  OverlayColour c;
  c.r = static_cast<uint8_t>((rgb >> 16) & 0xff);
  c.g = static_cast<uint8_t>((rgb >> 8) & 0xff);
  c.b = static_cast<uint8_t>(rgb & 0xff);
  return c;
}

void render_grey_background(const cv::Mat& grey, cv::Mat& out, OverlayChannelOrder /*order*/, int significant_bits) {
  check_output(out, "render_grey_background");
  if (grey.size() != out.size())
    throw std::invalid_argument("render_grey_background: the grey frame and the output image differ in size");
  cv::Mat grey8;
  if (grey.type() == CV_8UC1) {
    grey8 = grey;
  } else if (grey.type() == CV_16UC1) {
    if (significant_bits < 9 || significant_bits > 16)
      throw std::invalid_argument("render_grey_background: significant_bits must be in 9..16 for a 16-bit frame");
    grey.convertTo(grey8, CV_8U, 255.0 / ((1 << significant_bits) - 1));  // the full range to 0..255, for display
  } else {
    throw std::invalid_argument("render_grey_background: the grey frame must be CV_8UC1 or CV_16UC1");
  }
  // Grey in the three colour bytes, 255 in the padding byte: the same for
  // either order. cvtColor writes into out's own memory (same size and type).
  cv::Mat target = out;
  cv::cvtColor(grey8, target, cv::COLOR_GRAY2BGRA);
  CV_Assert(target.data == out.data);
}

void draw_overlay(cv::Mat& out, OverlayChannelOrder order, const std::vector<OverlayObject>& objects,
                  const OverlayLegend& legend, const OverlayStyle& style) {
  check_output(out, "draw_overlay");
  if (style.line_width_px < 1 || style.line_width_px > 32)
    throw std::invalid_argument("draw_overlay: line_width_px must be in 1..32, got " +
                                std::to_string(style.line_width_px));
  for (const OverlayObject& o : objects) {
    if (o.contour.empty()) continue;
    const cv::Scalar colour = to_scalar(style.colours[static_cast<int>(o.category)], order);
    if (style.fill) tint_region(out, o.contour, colour);
    draw_outline(out, o.contour, colour, style.line_width_px);
  }
  const cv::Scalar line_colour = to_scalar(style.length_line, order);
  for (const OverlayObject& o : objects) {
    if (!o.has_length_line || !std::isfinite(o.length_from.x) || !std::isfinite(o.length_from.y) ||
        !std::isfinite(o.length_to.x) || !std::isfinite(o.length_to.y))
      continue;
    // Endpoints to the nearest pixel, as Fig. 6.1 quantises them.
    const cv::Point a(static_cast<int>(std::lround(o.length_from.x)), static_cast<int>(std::lround(o.length_from.y)));
    const cv::Point b(static_cast<int>(std::lround(o.length_to.x)), static_cast<int>(std::lround(o.length_to.y)));
    cv::line(out, a, b, line_colour, style.line_width_px, cv::LINE_8);
  }
  if (style.legend) draw_legend(out, order, legend, style);
}

std::vector<std::string> overlay_legend_lines(const OverlayLegend& legend) {
  std::vector<std::string> lines;
  char text[160];
  if (legend.has_batch) {
    std::snprintf(text, sizeof text, "batch %llu%s: %.2f %% broken +/- %.2f (%llu kernels)",
                  static_cast<unsigned long long>(legend.batch), legend.partial ? " (partial)" : "", legend.broken_pct,
                  legend.ci95_half_width, static_cast<unsigned long long>(legend.kernels));
  } else {
    std::snprintf(text, sizeof text, "no batch reported yet");
  }
  lines.emplace_back(text);
  if (legend.has_batch && !legend.warnings.empty()) lines.push_back("warnings: " + legend.warnings);
  std::snprintf(text, sizeof text, "next batch: %llu kernels so far",
                static_cast<unsigned long long>(legend.kernels_in_progress));
  lines.emplace_back(text);
  return lines;
}

}  // namespace rice
