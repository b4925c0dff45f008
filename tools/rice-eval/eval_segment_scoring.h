// rice-eval segment: a method's binary as the later stages see it, and its
// scores against a scene's truth (ME, SEME, MHD per kernel, thesis §2.3),
// summed up into table rows.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "length/subpixel_edge.h"
#include "eval/eval_scenes.h"
#include "segment/post_filters.h"
#include "segment/segmenter.h"

namespace rice_eval::segment_eval {

// One frame through a method and the post filters of §3.3.2: holes filled,
// 8-connected objects, dust removed; what is left, drawn filled, is what the
// later stages see. Also returns the objects when kept is not null.
cv::Mat filtered_binary(const cv::Mat& image, const rice::SegmentParams& params,
                        std::vector<rice::SegmentedObject>* kept);

// The contour ricelength measures: each object's boundary moved to the
// grey-level edge (refine_boundary_to_edge with edge, by default ricelength's
// defaults), drawn as a mask of the pixels whose centre lies inside it.
cv::Mat length_contour_binary(const cv::Mat& image, const rice::SegmentParams& params,
                              const rice::SubpixelEdgeParams& edge = {});

// Scores of every grain observation of one experiment, per method.
struct MethodScores {
  std::vector<double> me, seme, mhd_px;
  std::vector<int> condition;  // index of the background or position of each observation
};

// One configuration per table row: ricesegment's defaults with the method
// set, and SMOOTHHYBRIDHIST's sigma over the tile grid as given.
rice::SegmentParams method_params(rice::SegmentMethod method, double smooth_sigma);
std::vector<rice::SegmentParams> all_method_params(double smooth_sigma);  // all_segment_methods() order

// Scores every kernel of the scene under each configuration (scores[m] for
// configs[m]), on the binary or, with length_contour, on the length contour
// found with edge.
void score_scene(const rice::EvalScene& scene, int condition, const std::vector<rice::SegmentParams>& configs,
                 std::vector<MethodScores>& scores, bool length_contour = false,
                 const rice::SubpixelEdgeParams& edge = {});

double mean_of(const std::vector<double>& v);
// Mean of v over the observations of one condition.
double mean_where(const std::vector<double>& v, const std::vector<int>& condition, int which);

struct TableRow {
  double me, seme, mhd, mhd_px;
};

// Comparisons at the tables' precision (3 decimals): a difference the table
// cannot show is not a win.
double shown(double v);
bool lower_on_all_three(const TableRow& a, const TableRow& b);
bool at_most_on_all_three(const TableRow& a, const TableRow& b);

// Means per method; MHD normalised by the largest MHD of any grain
// observation of any method in the experiment (§2.3).
std::vector<TableRow> summarise(const std::vector<MethodScores>& scores);

}  // namespace rice_eval::segment_eval
