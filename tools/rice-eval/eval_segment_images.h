// rice-eval segment: its images. The strip of one kernel's contour under
// every method (Appendix B) and the full field under GLOBALHIST and
// SMOOTHHYBRIDHIST.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "eval_segment_settings.h"

namespace rice_eval::segment_eval {

// Writes the strip (PNG): rows the nine methods, columns the three
// backgrounds of Exp. 3.6 and three places of Exp. 3.7 (Tables B.1, B.2).
// Returns 0, or 1 after printing why the file could not be written.
int write_strip(const std::string& path, const std::vector<std::vector<cv::Point2d>>& kernels,
                const SegmentEvalSettings& s);

// The full field at fall-off 0.9 under GLOBALHIST and SMOOTHHYBRIDHIST, side
// by side at half size: each method's objects (after the post filters)
// outlined in green on the frame, shown with a square-root display curve so
// that the dim corners can be seen (the methods see the frame as rendered).
// Returns 0, or 1 after printing why the file could not be written.
int write_field_image(const std::string& path, const std::vector<std::vector<cv::Point2d>>& kernels,
                      const SegmentEvalSettings& s);

}  // namespace rice_eval::segment_eval
