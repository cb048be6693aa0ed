// complete_by_symmetry: a seam gets its mirror image, on midline pieces and between twins.
#include "seamnet/reconstruct/symmetry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::polygon;
using testing_patterns::rect;

// Skirt front: a trapezoid, counter-clockwise from (0, 0). Bottom [0, 40], right side [40, 90.249],
// top [90.249, 120.249], left side [120.249, 170.498] (sides √2525 = 50.249 cm).
Panel front() { return polygon("front", {{0, 0}, {40, 0}, {35, 50}, {5, 50}}); }
// Skirt back: wider. Bottom [0, 44], right [44, 94.249], top [94.249, 128.249], left [128.249, 178.498].
Panel back() { return polygon("back", {{0, 0}, {44, 0}, {39, 50}, {5, 50}}); }
const double kSide = std::sqrt(2525.0);

Seam seam(int pa, double a0, double la, int pb, double b0, double lb) {
  return testing_patterns::make_seam(pa, a0, la, pb, b0, lb, true, 0.7);
}

TEST(SymmetryAxes, SymmetricPiecesOnlyAndNoBands) {
  Pattern p;
  p.panels = {front(), polygon("lopsided", {{0, 0}, {40, 0}, {30, 50}, {0, 50}}), rect("band", 0, 0, 60, 8),
              polygon("narrow", {{0, 0}, {8, 0}, {6, 30}, {2, 30}})};
  const std::vector<double> axes = symmetry_axes(p);
  ASSERT_EQ(axes.size(), 4u);
  EXPECT_DOUBLE_EQ(axes[0], 20.0);
  EXPECT_TRUE(std::isnan(axes[1]));
  EXPECT_TRUE(std::isnan(axes[2]));  // a near-rectangle
  EXPECT_TRUE(std::isnan(axes[3]));  // narrower than 10 cm
}

TEST(NearestPosition, ProjectsOntoTheOutline) {
  const Panel f = front();
  const Boundary b(f);
  EXPECT_NEAR(nearest_position(b, Vec2(20, -3)), 20.0, 0.01);
  EXPECT_NEAR(nearest_position(b, Vec2(35, 50)), 40 + kSide, 0.01);
  // Near the first corner: just before the loop closes or just after it starts.
  const double s = nearest_position(b, Vec2(0.1, 0.1));
  EXPECT_NEAR(std::min(s, b.length() - s), 0.1, 0.05);
}

TEST(CompleteBySymmetry, TheOtherSideSeamIsAdded) {
  Pattern p;
  p.panels = {front(), back()};
  const auto boundaries = make_boundaries(p);
  // The front's left side (from its top corner down) against the back's right side (bottom up).
  std::vector<Seam> seams{seam(0, 120 + 0.249, kSide, 1, 44, kSide)};
  seams[0].knots = {{0, 0}, {0.3, 0.4}, {1, 1}};
  ASSERT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 1);
  ASSERT_EQ(seams.size(), 2u);
  const Seam& m = seams[1];
  EXPECT_EQ(m.panel_a, 0);
  EXPECT_EQ(m.panel_b, 1);
  // The front's right side and the back's left side.
  EXPECT_NEAR(m.a.start_cm, 40, 0.01);
  EXPECT_NEAR(m.a.length_cm, kSide, 0.02);
  EXPECT_NEAR(m.b.start_cm, 128.249, 0.01);
  EXPECT_NEAR(m.b.length_cm, kSide, 0.02);
  EXPECT_TRUE(m.reversed);
  EXPECT_DOUBLE_EQ(m.confidence, 0.7);
  // The front's hem corner (its right side's start) meets the back's hem corner (its left side's end).
  ASSERT_EQ(m.knots.size(), 3u);
  EXPECT_NEAR(m.knots[1].first, 0.7, 1e-12);
  EXPECT_NEAR(m.knots[1].second, 0.6, 1e-12);
  const Vec2 a0 = boundaries[0].point_at(m.a.start_cm);
  const Vec2 b0 = boundaries[1].point_at(m.partner_position(0.0, boundaries[1]));
  EXPECT_NEAR(a0.y(), 0.0, 0.05);
  EXPECT_NEAR(b0.y(), 0.0, 0.05);

  // Run again: the image is sewn now, nothing more is added.
  EXPECT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 0);
}

TEST(CompleteBySymmetry, SeamsAcrossTheAxisAndTakenImagesStay) {
  Pattern p;
  p.panels = {front(), back()};
  const auto boundaries = make_boundaries(p);
  // Top edges sewn whole: their images are themselves.
  std::vector<Seam> seams{seam(0, 90.249, 30, 1, 94.249, 34)};
  EXPECT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 0);
  // One side seam whose image is already sewn (to anything): nothing added.
  seams = {seam(0, 120.249, kSide, 1, 44, kSide), seam(0, 45, 40, 1, 140, 30)};
  EXPECT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 0);
}

TEST(CompleteBySymmetry, ASleeveSeamMirrorsOntoTheOtherSleeve) {
  // A bodice with a symmetric sleeve cut twice. Sleeve perimeter positions: hem [0, 30], right
  // [30, 50.616], cap [50.616, 73.940], left [73.940, 94.556].
  Pattern p;
  p.panels = {back(), polygon("sleeve", {{0, 0}, {30, 0}, {25, 20}, {15, 26}, {5, 20}}),
              polygon("sleeve2", {{0, 0}, {30, 0}, {25, 20}, {15, 26}, {5, 20}})};
  const auto boundaries = make_boundaries(p);
  const std::vector<Seam> seam0{seam(0, 112, 12, 1, 40, 15)};
  // Known to be sleeves (stage 1's labels): the image lies on the other sleeve.
  std::vector<Seam> seams = seam0;
  const auto images = mirror_images(p, boundaries, {false, true, true});
  EXPECT_EQ(images[0].panel, 0);
  EXPECT_EQ(images[1].panel, 2);
  EXPECT_EQ(images[2].panel, 1);
  ASSERT_EQ(complete_by_symmetry(seams, boundaries, images), 1);
  const Seam& m = seams[1];
  EXPECT_EQ(m.panel_a, 0);
  EXPECT_EQ(m.panel_b, 2);
  EXPECT_NEAR(m.a.start_cm, 98.498, 0.01);  // the back's top [112, 124] at x 21.25..9.25 → x 22.75..34.75
  EXPECT_NEAR(m.a.length_cm, 12, 0.02);
  EXPECT_NEAR(m.b.start_cm, 69.556, 0.01);
  EXPECT_NEAR(m.b.length_cm, 15, 0.02);
  EXPECT_TRUE(m.reversed);
  // Not known: two symmetric pieces, each the other's only copy, read as a front and a back drawn
  // alike, each its own image.
  seams = seam0;
  EXPECT_EQ(mirror_images(p, boundaries)[1].panel, 1);
  ASSERT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 1);
  EXPECT_EQ(seams[1].panel_b, 1);
  // With a third copy nothing is told: no image.
  p.panels.push_back(p.panels[2]);
  EXPECT_EQ(mirror_images(p, make_boundaries(p))[1].panel, -1);
}

TEST(CompleteBySymmetry, ALeftHalfSeamMirrorsOntoItsRightHalf) {
  // GarmentCode-like front halves: the right half is the left one reflected (its loop runs the
  // other way round). Both loops: [0, 20], [20, 70], [70, 85], [85, 96.18], [96.18, 136.18].
  Pattern p;
  p.panels = {back(), polygon("left", {{0, 0}, {20, 0}, {20, 50}, {5, 50}, {0, 40}}),
              polygon("right", {{50, 0}, {30, 0}, {30, 50}, {45, 50}, {50, 40}})};
  const auto boundaries = make_boundaries(p);
  const auto images = mirror_images(p, boundaries);
  EXPECT_EQ(images[1].panel, 2);
  EXPECT_FALSE(images[1].flips);
  EXPECT_TRUE(images[0].flips);
  const double left_edge = boundaries[1].length() - 40;
  // The left half's outer edge (from (0, 40) down) against the back's left side.
  std::vector<Seam> seams{seam(1, left_edge, 40, 0, 128.249, kSide)};
  ASSERT_EQ(complete_by_symmetry(seams, boundaries, images), 1);
  const Seam& m = seams[1];
  EXPECT_EQ(m.panel_a, 2);
  EXPECT_EQ(m.panel_b, 0);
  EXPECT_NEAR(m.a.start_cm, left_edge, 0.01);  // the right half's outer edge, from (50, 40) down
  EXPECT_NEAR(m.a.length_cm, 40, 0.02);
  EXPECT_NEAR(m.b.start_cm, 44, 0.01);  // the back's right side
  EXPECT_NEAR(m.b.length_cm, kSide, 0.02);
  // One side's image runs backwards, the other's forwards: the direction turns.
  EXPECT_FALSE(m.reversed);
  // (50, 40), the image of the left half's (0, 40), meets what (0, 40)'s partner's image is.
  const Vec2 partner = boundaries[0].point_at(seams[0].partner_position(0.0, boundaries[0]));
  const Vec2 image_partner = boundaries[0].point_at(m.partner_position(0.0, boundaries[0]));
  EXPECT_NEAR(image_partner.x(), 44 - partner.x(), 0.05);
  EXPECT_NEAR(image_partner.y(), partner.y(), 0.05);
  // --no-mirror-twins: the halves have no image.
  SymmetryOptions o;
  o.twins = false;
  EXPECT_EQ(mirror_images(p, boundaries, {}, o)[1].panel, -1);
}

TEST(CompleteBySymmetry, ADartGetsItsTwin) {
  // A dart's two legs on the front's top edge, right of the axis: [95.249, 2] sewn to [97.249, 2].
  Pattern p;
  p.panels = {front()};
  const auto boundaries = make_boundaries(p);
  std::vector<Seam> seams{seam(0, 95.249, 2, 0, 97.249, 2)};
  ASSERT_EQ(complete_by_symmetry(seams, boundaries, mirror_images(p, boundaries)), 1);
  // The top edge runs −x from (35, 50) at 90.249: the legs lie at x 30..28 and 28..26; their
  // images at x 10..12 and 12..14 are the positions [113.249, 115.249] and [111.249, 113.249].
  const Seam& m = seams[1];
  EXPECT_NEAR(m.a.start_cm, 113.249, 0.01);
  EXPECT_NEAR(m.b.start_cm, 111.249, 0.01);
  EXPECT_NEAR(m.a.length_cm, 2, 0.01);
  EXPECT_NEAR(m.b.length_cm, 2, 0.01);
}

}  // namespace
}  // namespace seamnet
