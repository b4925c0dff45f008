#include "subpixel_edge.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "../core/approximate_angle.h"


namespace rice {

namespace {

// Bilinear sample of a single-channel frame at (x, y), clamped to the frame.
template <typename T>
double sample(const cv::Mat& gray, double x, double y) {
  x = std::clamp(x, 0.0, static_cast<double>(gray.cols - 1));
  y = std::clamp(y, 0.0, static_cast<double>(gray.rows - 1));
  const int x0 = std::min(static_cast<int>(x), std::max(gray.cols - 2, 0));
  const int y0 = std::min(static_cast<int>(y), std::max(gray.rows - 2, 0));
  const int x1 = std::min(x0 + 1, gray.cols - 1), y1 = std::min(y0 + 1, gray.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const T* r0 = gray.ptr<T>(y0);
  const T* r1 = gray.ptr<T>(y1);
  const double top = r0[x0] + fx * (static_cast<double>(r0[x1]) - r0[x0]);
  const double bottom = r1[x0] + fx * (static_cast<double>(r1[x1]) - r1[x0]);
  return top + fy * (bottom - top);
}

// The same sample where (x, y) is known to lie in [0, cols - 1) x [0, rows - 1):
// the clamps above change nothing there, so the value is identical.
template <typename T>
double sample_inside(const cv::Mat& gray, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const T* r0 = gray.ptr<T>(y0);
  const T* r1 = gray.ptr<T>(y0 + 1);
  const double top = r0[x0] + fx * (static_cast<double>(r0[x0 + 1]) - r0[x0]);
  const double bottom = r1[x0] + fx * (static_cast<double>(r1[x0 + 1]) - r1[x0]);
  return top + fy * (bottom - top);
}

// The grey profile across the edge at one boundary point: samples at
// offsets t_j = -inside_px + j * sample_step_px along the outward normal.
struct ProfileLayout {
  static constexpr int kMaxSamples = 64;  // the fast path's arrays; longer profiles take the general one
  int samples = 0;        // number of samples
  int inner_samples = 0;  // samples with t_j <= sample_step_px: where the inner level is looked for
  double first_t = 0.0, step = 0.0;
  double t[kMaxSamples] = {};  // t_j, for the first kMaxSamples samples
};

ProfileLayout profile_layout(const SubpixelEdgeParams& params) {
  ProfileLayout layout;
  layout.samples = static_cast<int>(std::floor((params.inside_px + params.outside_px) / params.sample_step_px)) + 1;
  layout.first_t = -params.inside_px;
  layout.step = params.sample_step_px;
  for (int j = 0; j < layout.samples; ++j) {
    const double t = -params.inside_px + j * params.sample_step_px;
    if (j < ProfileLayout::kMaxSamples) layout.t[j] = t;
    if (t <= params.sample_step_px + 1e-9) layout.inner_samples = j + 1;
  }
  return layout;
}

// Grey levels as doubles. For 8-bit frames from a table: a load in place of
// an integer-to-double conversion, which costs more here (the same values).
struct ByteLevels {
  double value[256];
  constexpr ByteLevels() : value() {
    for (int i = 0; i < 256; ++i) value[i] = i;
  }
};
constexpr ByteLevels kByteLevels{};
inline double level(uint8_t grey) { return kByteLevels.value[grey]; }
inline double level(uint16_t grey) { return grey; }

// Samples the profile from p along normal into profile; the samples' bilinear
// interpolation is that of sample() (sample_inside() when every sample lies
// strictly inside the frame, which is then the same value without the clamps).
template <typename T>
void sample_profile(const cv::Mat& gray, const ProfileLayout& layout, cv::Point2d p, cv::Point2d normal,
                    double* profile) {
  const double t_last = layout.first_t + (layout.samples - 1) * layout.step;
  const auto inside = [&](double t) {
    const double x = p.x + t * normal.x, y = p.y + t * normal.y;
    return x >= 0.0 && y >= 0.0 && x < gray.cols - 1 && y < gray.rows - 1;
  };
  if (layout.samples > ProfileLayout::kMaxSamples || !(inside(layout.first_t) && inside(t_last))) {
    for (int j = 0; j < layout.samples; ++j) {
      const double t = layout.first_t + j * layout.step;
      profile[j] = sample<T>(gray, p.x + t * normal.x, p.y + t * normal.y);
    }
    return;
  }
  // Both ends strictly inside the frame, so is every sample (a segment): no
  // clamps, and the rows addressed from one base pointer. In stages over all
  // samples, so that the compiler can vectorise the arithmetic and the
  // conversions (the same operations, sample by sample, as sample_inside()).
  constexpr int kMaxSamples = ProfileLayout::kMaxSamples;
  double x[kMaxSamples], y[kMaxSamples], fx[kMaxSamples], fy[kMaxSamples];
  int x0[kMaxSamples], y0[kMaxSamples];
  double a[kMaxSamples], b[kMaxSamples], c[kMaxSamples], d[kMaxSamples];
  const int samples = layout.samples;
  for (int j = 0; j < samples; ++j) {
    x[j] = p.x + layout.t[j] * normal.x;
    y[j] = p.y + layout.t[j] * normal.y;
  }
  for (int j = 0; j < samples; ++j) {
    x0[j] = static_cast<int>(x[j]);
    y0[j] = static_cast<int>(y[j]);
  }
  for (int j = 0; j < samples; ++j) {
    fx[j] = x[j] - x0[j];
    fy[j] = y[j] - y0[j];
  }
  const T* base = gray.ptr<T>(0);
  const size_t stride = gray.step[0] / sizeof(T);  // elements per row (step1(), which the compiler left out of line)
  for (int j = 0; j < samples; ++j) {
    const T* r0 = base + static_cast<size_t>(y0[j]) * stride + x0[j];
    const T* r1 = r0 + stride;
    a[j] = level(r0[0]);
    b[j] = level(r0[1]);
    c[j] = level(r1[0]);
    d[j] = level(r1[1]);
  }
  for (int j = 0; j < samples; ++j) {
    const double top = a[j] + fx[j] * (b[j] - a[j]);
    const double bottom = c[j] + fx[j] * (d[j] - c[j]);
    profile[j] = top + fy[j] * (bottom - top);
  }
}

// The area the profile holds beyond sample inner, the profile scaled to 1 at
// inner and 0 at background and clamped to [0, 1] (trapezoid rule, samples
// step apart): the scaled values beyond inner all at once (with SSE2 two at a time, the
// same operations as the scalar std::min(std::max(v, 0.0), 1.0)), then the
// trapezoids summed in order. scaled holds samples values.
double area_beyond(const double* profile, int samples, int inner, double background, double step, double* scaled) {
  const double contrast = profile[inner] - background;
  int j = (inner + 1) & ~1;  // only the samples beyond inner are used (from an even one, for the pairs)
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
  const __m128d level = _mm_set1_pd(background), range = _mm_set1_pd(contrast);
  for (; j + 2 <= samples; j += 2) {
    const __m128d v = _mm_div_pd(_mm_sub_pd(_mm_loadu_pd(profile + j), level), range);
    // maxpd(0, v) is 0 where 0 > v, else v: std::max(v, 0.0); minpd(1, w) is 1 where 1 < w, else w: std::min(w, 1.0).
    _mm_storeu_pd(scaled + j, _mm_min_pd(one, _mm_max_pd(zero, v)));
  }
#endif
  for (; j < samples; ++j) scaled[j] = std::min(std::max((profile[j] - background) / contrast, 0.0), 1.0);
  double area = 0.0;
  double previous = 1.0;
  for (j = inner + 1; j < samples; ++j) {
    area += 0.5 * (previous + scaled[j]) * step;
    previous = scaled[j];
  }
  return area;
}

constexpr size_t kPrefetchAhead = 8;  // boundary points

template <typename T>
std::vector<cv::Point2d> refine(const cv::Mat& gray, ContourView contour, const SubpixelEdgeParams& params) {
  const size_t n = contour.size;
  std::vector<cv::Point2d> refined(contour.begin(), contour.end());
  if (n < 3) return refined;
  // Orientation: with a positive shoelace sum the interior lies to the left
  // of the direction of travel, (-t.y, t.x); the outward normal is the other side.
  int64_t twice_area = 0;
  for (size_t i = 0; i < n; ++i) {
    const cv::Point& p = contour[i];
    const cv::Point& q = contour[i + 1 < n ? i + 1 : 0];
    twice_area += static_cast<int64_t>(p.x) * q.y - static_cast<int64_t>(q.x) * p.y;
  }
  const double side = twice_area >= 0 ? 1.0 : -1.0;
  const size_t k = std::min(static_cast<size_t>(params.tangent_half_window), (n - 1) / 2);
  const ProfileLayout layout = profile_layout(params);
  const int samples = layout.samples;
  std::vector<double> profile(static_cast<size_t>(samples)), scaled(static_cast<size_t>(samples));
  // The tangent at i runs from point i - k to point i + k (cyclic; kept as
  // indices stepped with the loop: a modulo per point costs more than the rest).
  size_t ahead = k, behind = n - k;
  for (size_t i = 0; i < n; ++i, ahead = ahead + 1 < n ? ahead + 1 : 0, behind = behind + 1 < n ? behind + 1 : 0) {
    // The tangent's components are integers: their squares sum exactly, and
    // the square root is the correctly rounded norm.
    const cv::Point d = contour[ahead] - contour[behind];
    const double norm2 = static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y;
    if (norm2 == 0.0) continue;
    const double norm = std::sqrt(norm2);
    const cv::Point2d normal = side * cv::Point2d(d.y / norm, -d.x / norm);
    const cv::Point2d p = contour[i];
    // The frame is usually out of cache by now: ask for the rows around a
    // point a few steps ahead (the profile reaches about 3 px either side).
    {
      const cv::Point& ahead_point = contour[i + kPrefetchAhead < n ? i + kPrefetchAhead : (i + kPrefetchAhead) % n];
      const int row = std::clamp(ahead_point.y, 0, gray.rows - 1), col = std::clamp(ahead_point.x, 0, gray.cols - 1);
      for (int dy : {-3, 0, 3}) {
        const int r = std::clamp(row + dy, 0, gray.rows - 1);
        __builtin_prefetch(gray.ptr<T>(r) + col);
      }
    }
    sample_profile<T>(gray, layout, p, normal, profile.data());
    int inner = 0;  // index of the profile's maximum up to the pixel centre (+ one step)
    for (int j = 1; j < layout.inner_samples; ++j)
      inner = profile[static_cast<size_t>(j)] > profile[static_cast<size_t>(inner)] ? j : inner;
    const double inner_level = profile[static_cast<size_t>(inner)];
    const double background =
        0.5 * (profile[static_cast<size_t>(samples - 1)] + profile[static_cast<size_t>(samples - 2)]);
    if (!(inner_level - background >= params.min_relative_contrast * inner_level) || inner_level <= 0.0) continue;
    const double t_inner = layout.first_t + inner * layout.step;
    if (params.locator == EdgeLocator::area) {
      // The edge lies as far beyond the inner level's position as the profile,
      // scaled to 1 inside and 0 outside, holds area (trapezoid rule).
      refined[i] = p + (t_inner + area_beyond(profile.data(), samples, inner, background, layout.step,
                                              scaled.data())) *
                           normal;
      continue;
    }
    const double half = 0.5 * (inner_level + background);
    for (int j = inner + 1; j < samples; ++j) {
      const double g1 = profile[static_cast<size_t>(j)];
      if (g1 >= half) continue;
      const double g0 = profile[static_cast<size_t>(j - 1)];
      const double t0 = layout.first_t + (j - 1) * layout.step;
      const double t = t0 + layout.step * (g0 - half) / (g0 - g1);
      refined[i] = p + t * normal;
      break;
    }
  }
  return refined;
}

// Direction (unit) of the total-least-squares line through pts[first .. first + count - 1] (cyclic).
struct FittedLine {
  cv::Point2d point;      // the points' mean
  cv::Point2d direction;  // unit, from the first point towards the last
};

// pts holds the boundary twice over (2 n points), so that first + count <= 2 n never wraps.
// Not cv::fitLine: it takes float points and returns a float line, and at
// frame coordinates near 1,000 px a float resolves only 6e-5 px, which would
// move the restored corners; this is the same total-least-squares line in double.
// The mean and the second central moments (sums) of pts[first .. first + count - 1].
struct LineMoments {
  cv::Point2d mean;
  double sxx = 0, sxy = 0, syy = 0;
};

LineMoments line_moments(const std::vector<cv::Point2d>& pts, size_t first, size_t count) {
  LineMoments m;
  m.mean = cv::Point2d(0, 0);
  for (size_t j = 0; j < count; ++j) m.mean += pts[first + j];
  m.mean *= 1.0 / static_cast<double>(count);
  for (size_t j = 0; j < count; ++j) {
    const cv::Point2d d = pts[first + j] - m.mean;
    m.sxx += d.x * d.x;
    m.sxy += d.x * d.y;
    m.syy += d.y * d.y;
  }
  return m;
}

FittedLine fit_line(const std::vector<cv::Point2d>& pts, size_t first, size_t count) {
  const LineMoments m = line_moments(pts, first, count);
  const double angle = 0.5 * std::atan2(2 * m.sxy, m.sxx - m.syy);
  cv::Point2d direction(std::cos(angle), std::sin(angle));
  if (direction.dot(pts[first + count - 1] - pts[first]) < 0) direction = -direction;
  return {m.mean, direction};
}

// The direction fit_line gives, without its trigonometry (the half angle from
// the double angle's cosine), for the quick test of restore_corners; false
// where the points have almost no direction (then only fit_line may decide).
bool quick_direction(const std::vector<cv::Point2d>& pts, size_t first, size_t count, cv::Point2d& direction) {
  const LineMoments m = line_moments(pts, first, count);
  const double a = m.sxx - m.syy, b = 2 * m.sxy;
  const double r = std::sqrt(a * a + b * b);
  if (!(r > 1e-6 * (m.sxx + m.syy))) return false;
  const double cos_double = a / r;
  direction.x = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos_double)));
  direction.y = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - cos_double))), b);
  if (direction.dot(pts[first + count - 1] - pts[first]) < 0) direction = -direction;
  return true;
}

// quick_direction of the windows pts[first .. first + count - 1] for every
// first in [0, windows), pts the boundary held twice over (xs and ys its
// coordinates): with SSE2 two windows at a time, in the same operations in
// the same order, so the same values.
void quick_directions(const std::vector<cv::Point2d>& pts, const double* xs, const double* ys, size_t windows,
                      size_t count, cv::Point2d* direction, uint8_t* directed) {
  size_t first = 0;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd(), half = _mm_set1_pd(0.5), one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0);
  const __m128d share = _mm_set1_pd(1.0 / static_cast<double>(count)), tiny = _mm_set1_pd(1e-6);
  const __m128d sign = _mm_set1_pd(-0.0);
  for (; first + 2 <= windows; first += 2) {
    __m128d mx = zero, my = zero;
    for (size_t j = 0; j < count; ++j) {
      mx = _mm_add_pd(mx, _mm_loadu_pd(xs + first + j));
      my = _mm_add_pd(my, _mm_loadu_pd(ys + first + j));
    }
    mx = _mm_mul_pd(mx, share);
    my = _mm_mul_pd(my, share);
    __m128d sxx = zero, sxy = zero, syy = zero;
    for (size_t j = 0; j < count; ++j) {
      const __m128d dx = _mm_sub_pd(_mm_loadu_pd(xs + first + j), mx);
      const __m128d dy = _mm_sub_pd(_mm_loadu_pd(ys + first + j), my);
      sxx = _mm_add_pd(sxx, _mm_mul_pd(dx, dx));
      sxy = _mm_add_pd(sxy, _mm_mul_pd(dx, dy));
      syy = _mm_add_pd(syy, _mm_mul_pd(dy, dy));
    }
    const __m128d a = _mm_sub_pd(sxx, syy), b = _mm_mul_pd(two, sxy);
    const __m128d r = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(a, a), _mm_mul_pd(b, b)));
    const int ok = _mm_movemask_pd(_mm_cmpgt_pd(r, _mm_mul_pd(tiny, _mm_add_pd(sxx, syy))));
    const __m128d cos_double = _mm_div_pd(a, r);
    // std::max(0.0, v) is v where v > 0, else 0: maxpd(v, 0) (which also gives 0 for a NaN v).
    __m128d ux = _mm_sqrt_pd(_mm_max_pd(_mm_mul_pd(half, _mm_add_pd(one, cos_double)), zero));
    __m128d uy = _mm_sqrt_pd(_mm_max_pd(_mm_mul_pd(half, _mm_sub_pd(one, cos_double)), zero));
    uy = _mm_or_pd(_mm_andnot_pd(sign, uy), _mm_and_pd(sign, b));  // copysign
    const __m128d ex = _mm_sub_pd(_mm_loadu_pd(xs + first + count - 1), _mm_loadu_pd(xs + first));
    const __m128d ey = _mm_sub_pd(_mm_loadu_pd(ys + first + count - 1), _mm_loadu_pd(ys + first));
    const __m128d flip = _mm_and_pd(_mm_cmplt_pd(_mm_add_pd(_mm_mul_pd(ux, ex), _mm_mul_pd(uy, ey)), zero), sign);
    ux = _mm_xor_pd(ux, flip);
    uy = _mm_xor_pd(uy, flip);
    _mm_storeu_pd(&direction[first].x, _mm_unpacklo_pd(ux, uy));
    _mm_storeu_pd(&direction[first + 1].x, _mm_unpackhi_pd(ux, uy));
    directed[first] = static_cast<uint8_t>(ok & 1);
    directed[first + 1] = static_cast<uint8_t>((ok >> 1) & 1);
  }
#else
  (void)xs;
  (void)ys;
#endif
  for (; first < windows; ++first) directed[first] = quick_direction(pts, first, count, direction[first]);
}

double angle_between(cv::Point2d u, cv::Point2d v) {
  return std::atan2(std::abs(u.x * v.y - u.y * v.x), u.x * v.x + u.y * v.y);
}

// Distance from x to the boundary polygon near point i (its segments from i - 2 to i + 2).
// pts holds the n boundary points (or more: the boundary twice over).
double beyond_boundary(const std::vector<cv::Point2d>& pts, size_t n, size_t i, const cv::Point2d& x) {
  double nearest = cv::norm(x - pts[i]);
  for (size_t k = 0; k < 4; ++k) {
    const cv::Point2d a = pts[(i + n - 2 + k) % n], b = pts[(i + n - 1 + k) % n];
    const cv::Point2d ab = b - a;
    const double length2 = ab.dot(ab);
    const double t = length2 > 0.0 ? std::clamp((x - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, cv::norm(x - (a + t * ab)));
  }
  return nearest;
}

}  // namespace

void restore_corners(std::vector<cv::Point2d>& edge, const SubpixelEdgeParams& params) {
  const size_t n = edge.size();
  const size_t gap = static_cast<size_t>(params.corner_gap_points);
  const size_t side = static_cast<size_t>(params.corner_side_points);
  const size_t half = side / 2;
  if (half < 2 || n < 2 * (gap + side) + 1) return;
  const double min_turn = params.corner_min_turn_deg * CV_PI / 180.0;
  // A point whose side lines turn clearly less than min_turn (the cosine of
  // the turn more than this above cos(min_turn)) is no corner: most points,
  // told by quick_direction; the others take the full test below, whose
  // results are those of fit_line alone.
  const double quick_cos_limit = std::cos(min_turn) + 1e-7;
  // Scratch space, kept between calls (one per thread).
  struct Scratch {
    std::vector<cv::Point2d> twice, side_direction, half_direction, corner;
    std::vector<double> xs, ys, turn, shift;
    std::vector<uint8_t> side_directed, half_directed;
  };
  thread_local Scratch scratch;
  // The boundary twice over, for the side lines without wrapping; its first
  // n points are the boundary as it was before any corner is moved.
  std::vector<cv::Point2d>& twice = scratch.twice;
  twice.assign(edge.begin(), edge.end());
  twice.insert(twice.end(), edge.begin(), edge.end());
  const std::vector<cv::Point2d>& points = twice;  // indexed below n
  scratch.xs.resize(2 * n);
  scratch.ys.resize(2 * n);
  for (size_t j = 0; j < 2 * n; ++j) {
    scratch.xs[j] = twice[j].x;
    scratch.ys[j] = twice[j].y;
  }
  // The quick direction of the side line starting at each point (a point's
  // back and front sides are two of these), and of the half side lines that
  // the straightness test takes (starting up to side - half past n).
  std::vector<cv::Point2d>& side_direction = scratch.side_direction;
  std::vector<uint8_t>& side_directed = scratch.side_directed;
  side_direction.resize(n);
  side_directed.resize(n);
  quick_directions(twice, scratch.xs.data(), scratch.ys.data(), n, side, side_direction.data(), side_directed.data());
  const size_t half_windows = n + side - half + 1;
  std::vector<cv::Point2d>& half_direction = scratch.half_direction;
  std::vector<uint8_t>& half_directed = scratch.half_directed;
  half_direction.resize(half_windows);
  half_directed.resize(half_windows);
  quick_directions(twice, scratch.xs.data(), scratch.ys.data(), half_windows, half, half_direction.data(),
                   half_directed.data());
  // Turn between the two side lines at each point, and the corner they meet in.
  std::vector<double>& turn = scratch.turn;
  std::vector<double>& shift = scratch.shift;
  std::vector<cv::Point2d>& corner = scratch.corner;
  turn.assign(n, 0.0);
  shift.assign(n, 0.0);
  corner.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t back_first = (i + n - gap - side + 1) % n;  // back side: i - gap - side + 1 .. i - gap
    const size_t front_first = (i + gap) % n;                // front side: i + gap .. i + gap + side - 1
    if (side_directed[back_first] && side_directed[front_first]) {
      const cv::Point2d& quick_back = side_direction[back_first];
      const cv::Point2d& quick_front = side_direction[front_first];
      if (quick_back.dot(quick_front) > quick_cos_limit) continue;
      // The straightness test below, told quickly where it fails clearly
      // (a round tip's sides turn about a third as much as its lines).
      const size_t b1_first = back_first + side - half, f1_first = front_first + side - half;
      if (half_directed[back_first] && half_directed[b1_first] && half_directed[front_first] &&
          half_directed[f1_first]) {
        const cv::Point2d& b0 = half_direction[back_first];
        const cv::Point2d& b1 = half_direction[b1_first];
        const cv::Point2d& f0 = half_direction[front_first];
        const cv::Point2d& f1 = half_direction[f1_first];
        // In approximate angles, each side's turn at least its error below
        // and the corner's at least its error above the std::atan2 values
        // (core/approximate_angle.h): where this holds, so does the test on
        // those values, which fit_line's directions fail as well.
        const auto angle = [](const cv::Point2d& u, const cv::Point2d& v) {
          return approximate_angle_between(u.x, u.y, v.x, v.y);
        };
        const double quick_limit =
            params.corner_max_side_turn_share * (angle(quick_back, quick_front) + kApproximateAngleMaxError);
        if (angle(b0, b1) - kApproximateAngleMaxError > quick_limit * (1.0 + 1e-6) + 1e-7 ||
            angle(f0, f1) - kApproximateAngleMaxError > quick_limit * (1.0 + 1e-6) + 1e-7)
          continue;
      }
    }
    const FittedLine back = fit_line(twice, back_first, side), front = fit_line(twice, front_first, side);
    const double between = angle_between(back.direction, front.direction);
    if (between < min_turn) continue;
    // Each side must be straight: its near and far halves turn much less than the corner does
    // (on a round tip of any radius they turn about a third as much).
    const double back_turn = angle_between(fit_line(twice, back_first, half).direction,
                                           fit_line(twice, back_first + side - half, half).direction);
    const double front_turn = angle_between(fit_line(twice, front_first, half).direction,
                                            fit_line(twice, front_first + side - half, half).direction);
    const double side_limit = params.corner_max_side_turn_share * between;
    if (back_turn > side_limit || front_turn > side_limit) continue;
    // Intersection of the two lines.
    const cv::Point2d r = front.point - back.point;
    const double denominator = back.direction.x * front.direction.y - back.direction.y * front.direction.x;
    if (std::abs(denominator) < 1e-9) continue;
    const double s = (r.x * front.direction.y - r.y * front.direction.x) / denominator;
    const cv::Point2d x = back.point + s * back.direction;
    // Only a corner that sticks out (the iso-contour cuts convex corners) and lies near the point.
    const cv::Point2d chord = points[(i + gap) % n] - points[(i + n - gap) % n];
    const cv::Point2d from_chord = x - points[(i + n - gap) % n];
    const cv::Point2d to_point = points[i] - points[(i + n - gap) % n];
    const double x_side = chord.x * from_chord.y - chord.y * from_chord.x;
    const double p_side = chord.x * to_point.y - chord.y * to_point.x;
    if (x_side * p_side <= 0.0 || std::abs(x_side) < std::abs(p_side)) continue;
    const double moved = cv::norm(x - points[i]);
    if (moved > params.corner_max_shift_px) continue;
    // A sharp corner: no further beyond the boundary than the edge's own
    // rounding of one (interior angle pi - between).
    if (beyond_boundary(points, n, i, x) > params.corner_max_rounding_px / std::sin(0.5 * (CV_PI - between))) continue;
    turn[i] = between;
    shift[i] = moved;
    corner[i] = x;
  }
  // One corner per run of candidates: the point nearest to where its lines meet.
  for (size_t i = 0; i < n; ++i) {
    if (turn[i] == 0.0) continue;
    const size_t before = (i + n - 1) % n, after = (i + 1) % n;
    if ((turn[before] != 0.0 && shift[before] < shift[i]) || (turn[after] != 0.0 && shift[after] <= shift[i])) continue;
    edge[i] = corner[i];
  }
}

std::vector<cv::Point2d> refine_boundary_to_edge(const cv::Mat& gray, ContourView contour,
                                                 const SubpixelEdgeParams& params) {
  if (contour.empty()) throw std::invalid_argument("refine_boundary_to_edge: contour is empty");
  if (gray.empty() || (gray.type() != CV_8UC1 && gray.type() != CV_16UC1))
    throw std::invalid_argument("refine_boundary_to_edge: the frame must be a non-empty CV_8UC1 or CV_16UC1 image");
  if (!(params.inside_px > 0.0) || !(params.outside_px > 0.0) || !(params.sample_step_px > 0.0) ||
      params.tangent_half_window < 1 || params.sample_step_px > params.inside_px + params.outside_px ||
      !(params.min_relative_contrast >= 0.0 && params.min_relative_contrast < 1.0) || params.corner_gap_points < 1 ||
      params.corner_side_points < 4 || !(params.corner_max_rounding_px > 0.0))
    throw std::invalid_argument(
        "refine_boundary_to_edge: inside_px, outside_px and sample_step_px must be > 0 (the step no longer than the "
        "profile), tangent_half_window >= 1, min_relative_contrast in [0, 1), corner_gap_points >= 1, "
        "corner_side_points >= 4 and corner_max_rounding_px > 0");
  std::vector<cv::Point2d> edge =
      gray.type() == CV_8UC1 ? refine<uint8_t>(gray, contour, params) : refine<uint16_t>(gray, contour, params);
  if (params.restore_corners) restore_corners(edge, params);
  return edge;
}

}  // namespace rice
