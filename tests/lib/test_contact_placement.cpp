#include "sim/contact_placement.h"

#include <vector>

#include <gtest/gtest.h>

using rice::sim::bodies_overlap;
using rice::sim::contact_shift;
using rice::sim::PlacedBody;

namespace {

// A w x h block of body pixels with its top-left pixel at (x, y).
PlacedBody block(int x, int y, int w, int h) {
  PlacedBody b;
  b.roi = cv::Rect(x, y, w, h);
  b.mask = cv::Mat(h, w, CV_8UC1, cv::Scalar(255));
  b.centre = cv::Point2d(x + 0.5 * w, y + 0.5 * h);
  return b;
}

int shared_pixels(PlacedBody a, const cv::Point& shift, const PlacedBody& b) {
  a.roi += shift;
  const cv::Rect common = a.roi & b.roi;
  return common.area();  // solid blocks: the common rectangle
}

// The slide contact_shift finds (a free place within 100 px expected).
cv::Point slide(const PlacedBody& body, const std::vector<PlacedBody>& placed, double axis_angle_rad) {
  cv::Point shift(-999, -999);
  EXPECT_TRUE(contact_shift(body, placed, axis_angle_rad, 100, &shift));
  return shift;
}

}  // namespace

TEST(ContactPlacement, NothingToMoveWhenNothingOverlaps) {
  const std::vector<PlacedBody> placed = {block(100, 100, 10, 40)};
  cv::Point shift(7, 7);
  // Columns 110-119: the block ends at column 109; adjacent, not overlapping.
  EXPECT_TRUE(contact_shift(block(110, 100, 10, 40), placed, 0.0, 100, &shift));
  EXPECT_EQ(shift, cv::Point(0, 0));
  EXPECT_FALSE(bodies_overlap(block(110, 100, 10, 40), placed[0]));
  EXPECT_TRUE(bodies_overlap(block(109, 100, 10, 40), placed[0]));
}

// Two upright 10 x 40 px bars, the second 5 px to the right of the first: it
// slides right (centre to centre) to the last position sharing pixels, its
// left column on the first's right column 109, i.e. by 4 px; one more pixel
// and they would not touch.
TEST(ContactPlacement, SlidesAwayUntilTheBodiesOnlyTouch) {
  const std::vector<PlacedBody> placed = {block(100, 100, 10, 40)};
  const PlacedBody body = block(105, 100, 10, 40);
  const cv::Point shift = slide(body, placed, 1.5708);
  EXPECT_EQ(shift, cv::Point(4, 0));
  EXPECT_EQ(shared_pixels(body, shift, placed[0]), 40);  // one column of 40 px
  EXPECT_EQ(shared_pixels(body, shift + cv::Point(1, 0), placed[0]), 0);
}

// On the same centre the body slides along its own minor axis: a horizontal
// bar (axis angle 0) moves down (+y) until its top row lies on the other's
// bottom row, 9 px for a 10 px tall bar.
TEST(ContactPlacement, OnTheSameCentreItSlidesAcrossItsOwnAxis) {
  const std::vector<PlacedBody> placed = {block(100, 100, 40, 10)};
  EXPECT_EQ(slide(block(100, 100, 40, 10), placed, 0.0), cv::Point(0, 9));
}

// A third block lies in the way: the body slides on past it, to rest against
// it (sharing its last column), overlapping neither.
TEST(ContactPlacement, SlidesPastABodyInTheWay) {
  const std::vector<PlacedBody> placed = {block(100, 100, 10, 10), block(112, 100, 10, 10)};
  const PlacedBody body = block(104, 100, 10, 10);  // overlaps the first; the second lies 8 px further right
  const cv::Point shift = slide(body, placed, 1.5708);
  // Free from x = 122 on (the second ends at column 121): the last shared position is x = 121, a shift of 17.
  EXPECT_EQ(shift, cv::Point(17, 0));
  EXPECT_EQ(shared_pixels(body, shift, placed[1]), 10);
  EXPECT_EQ(shared_pixels(body, shift, placed[0]), 0);
}

TEST(ContactPlacement, GivesUpBeyondTheLongestSlide) {
  const std::vector<PlacedBody> placed = {block(100, 100, 10, 40)};
  cv::Point shift;
  EXPECT_FALSE(contact_shift(block(101, 100, 10, 40), placed, 1.5708, 5, &shift));  // needs 9 px
}
