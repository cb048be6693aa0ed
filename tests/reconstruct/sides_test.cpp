// keep_sides_apart: seams between twins of two pairs join pieces of one side of the garment.
#include "seamnet/reconstruct/sides.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::polygon;

// A left front half (counter-clockwise; bottom edge [0, 30]) and its mirror twin, the right half
// (x ↦ 100 − x, drawn clockwise; bottom edge [0, 30] again); a left sleeve-like triangle (bottom
// [0, 40], slanted side [40, 82.43], from (40, 0) to (10, 30)) and its twin (x ↦ 200 − x, the
// same positions). Panels 0, 1 = the fronts, 2, 3 = the sleeves.
Pattern twins() {
  Pattern p;
  p.panels = {polygon("front_l", {{0, 0}, {30, 0}, {20, 50}, {0, 30}}),
              polygon("front_r", {{100, 0}, {70, 0}, {80, 50}, {100, 30}}),
              polygon("sleeve_l", {{0, 0}, {40, 0}, {10, 30}}),
              polygon("sleeve_r", {{200, 0}, {160, 0}, {190, 30}})};
  return p;
}

Seam seam(int pa, double a0, double la, int pb, double b0, double lb) {
  return testing_patterns::make_seam(pa, a0, la, pb, b0, lb, true, 0.8);
}

TEST(KeepSidesApart, TheShorterSeamAcrossTheSidesMovesToTheFreeTwin) {
  const Pattern p = twins();
  const auto boundaries = make_boundaries(p);
  const auto images = mirror_images(p, boundaries);
  ASSERT_EQ(images[0].panel, 1);
  ASSERT_EQ(images[2].panel, 3);
  // The left front's hem to the left sleeve's hem (30 cm), and the right front's hem to the left
  // sleeve's slanted side (20 cm): the two fronts on one sleeve, the garment twisted.
  std::vector<Seam> seams{seam(0, 0, 30, 2, 0, 40), seam(1, 0, 30, 2, 40, 20)};
  ASSERT_EQ(keep_sides_apart(seams, images, boundaries), 1);
  EXPECT_EQ(seams[0].panel_a, 0);  // the longer one stays
  EXPECT_EQ(seams[0].panel_b, 2);
  // The left front's hem is sewn already, so the sleeve end moves: onto the right sleeve's image
  // of the same stretch (loops run opposite ways, so the image runs forward from (160, 0)).
  EXPECT_EQ(seams[1].panel_a, 1);
  EXPECT_EQ(seams[1].panel_b, 3);
  EXPECT_NEAR(seams[1].b.start_cm, 40.0, 0.05);
  EXPECT_NEAR(seams[1].b.length_cm, 20.0, 0.05);
  EXPECT_TRUE(seams[1].reversed);
  EXPECT_NEAR(seams[1].a.start_cm, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(seams[1].confidence, 0.8);
  // Now every seam joins one side: nothing more to move.
  EXPECT_EQ(keep_sides_apart(seams, images, boundaries), 0);
}

TEST(KeepSidesApart, SeamsOnOneSideAndSeamsWithinAPairStay) {
  const Pattern p = twins();
  const auto boundaries = make_boundaries(p);
  const auto images = mirror_images(p, boundaries);
  const std::vector<Seam> before{seam(0, 0, 30, 2, 0, 40), seam(1, 0, 30, 3, 0, 40),
                                 seam(0, 30 + 50.99, 30, 1, 30 + 50.99, 30), seam(2, 40, 20, 2, 62.43, 20)};
  std::vector<Seam> seams = before;
  EXPECT_EQ(keep_sides_apart(seams, images, boundaries), 0);
  for (size_t k = 0; k < seams.size(); ++k) {
    EXPECT_EQ(seams[k].panel_a, before[k].panel_a);
    EXPECT_EQ(seams[k].panel_b, before[k].panel_b);
    EXPECT_DOUBLE_EQ(seams[k].a.start_cm, before[k].a.start_cm);
    EXPECT_DOUBLE_EQ(seams[k].b.start_cm, before[k].b.start_cm);
  }
}

TEST(KeepSidesApart, AMoveNeedsAFreeImage) {
  const Pattern p = twins();
  const auto boundaries = make_boundaries(p);
  const auto images = mirror_images(p, boundaries);
  // As in the first test, but the right sleeve's slanted side is sewn to the left front's top.
  std::vector<Seam> seams{seam(0, 0, 30, 2, 0, 40), seam(1, 0, 30, 2, 40, 20), seam(0, 30, 20, 3, 40, 20)};
  const std::vector<Seam> before = seams;
  // Links: 0–2 (30), 1–2 (20), 0–3 (20): sides {0, 2}, {1, 3} keep 30 cm; {0, 3}, {1, 2} keep 40.
  // So 0–2 crosses, and both its images (1's hem, 3's hem) are free: it moves.
  EXPECT_EQ(keep_sides_apart(seams, images, boundaries), 1);
  EXPECT_EQ(seams[1].panel_a, 1);
  EXPECT_EQ(seams[1].panel_b, 2);
  EXPECT_EQ(seams[2].panel_a, 0);
  EXPECT_EQ(seams[2].panel_b, 3);
  EXPECT_TRUE((seams[0].panel_a == 1 && seams[0].panel_b == 2) || (seams[0].panel_a == 0 && seams[0].panel_b == 3));
  // With the hems of both twins sewn already, the crossing seam has nowhere to go.
  std::vector<Seam> full = before;
  full.push_back(seam(1, 0, 30, 1, 0, 30));  // a stand-in claim on the right front's hem
  full.push_back(seam(3, 0, 40, 3, 0, 40));  // and on the right sleeve's
  EXPECT_EQ(keep_sides_apart(full, images, boundaries), 0);
  EXPECT_EQ(full[0].panel_a, 0);
  EXPECT_EQ(full[0].panel_b, 2);
}

TEST(KeepSidesApart, TwoCopiesWithoutMirrorTwinsAreTwinsByTranslation) {
  Pattern p = twins();
  // Two copies of a band-like piece, drawn alike (no mirror twins: identical and not symmetric).
  p.panels.push_back(polygon("collar_a", {{0, 0}, {12, 0}, {10, 3}, {0, 4}}));
  p.panels.push_back(polygon("collar_b", {{50, 0}, {62, 0}, {60, 3}, {50, 4}}));
  const auto boundaries = make_boundaries(p);
  auto images = mirror_images(p, boundaries);
  images[4].panel = images[5].panel = -1;
  // The left front's top to collar a (long), the right front's top to collar a too (shorter).
  std::vector<Seam> seams{seam(0, 30, 20, 4, 0, 12), seam(1, 30, 10, 4, 12, 3.6)};
  EXPECT_EQ(keep_sides_apart(seams, images, boundaries), 0);  // without copies: no pair for 4, 5
  const std::vector<int> copies{0, 1, 2, 3, 4, 4};
  ASSERT_EQ(keep_sides_apart(seams, images, boundaries, copies), 1);
  // The second seam's collar end moves to collar b, same position (a translation).
  EXPECT_EQ(seams[1].panel_b, 5);
  EXPECT_NEAR(seams[1].b.start_cm, 12.0, 0.05);
  EXPECT_NEAR(seams[1].b.length_cm, 3.6, 0.05);
  EXPECT_TRUE(seams[1].reversed);  // a translation keeps the seam's sense

  // A copy drawn the other way round is a front and a back (GarmentCode), not a left and a right.
  Pattern q = p;
  q.panels[5] = polygon("collar_b", {{50, 4}, {60, 3}, {62, 0}, {50, 0}});
  const auto bq = make_boundaries(q);
  std::vector<Seam> sq{seam(0, 30, 20, 4, 0, 12), seam(1, 30, 10, 4, 12, 3.6)};
  EXPECT_EQ(keep_sides_apart(sq, images, bq, copies), 0);
}

}  // namespace
}  // namespace seamnet
