// insert_unsewn_panels: a four-panel skirt's side panels, left with no seam, let into the side
// seams that the networks sewed between its front and back.
#include "seamnet/reconstruct/insert.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::make_seam;
using testing_patterns::rect;

// A front 40 × 60 drawn counter-clockwise (bottom [0, 40], right side [40, 100] going up, top
// [100, 140], left side [140, 200] going down), a back 40 × 60 drawn clockwise (left side
// [0, 60] going up, top [60, 100], right side [100, 160] going down, bottom [160, 200]), and two
// side panels 15 × 59 counter-clockwise (bottom [0, 15], right [15, 74] up, top [74, 89], left
// [89, 148] down). The front and the back are sewn to each other at both sides, low-x side to
// high-x side, top to top.
struct FourPanels {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners{{0, 40, 100, 140}, {0, 60, 100, 160}, {0, 15, 74, 89}, {0, 15, 74, 89}};
  std::vector<Seam> seams{make_seam(0, 140, 60, 1, 100, 60, false), make_seam(0, 40, 60, 1, 0, 60, false)};
  std::vector<bool> skirts{true, true, true, true};
  explicit FourPanels(double side_height = 59) {
    pattern.panels = {rect("front", 0, 0, 40, 60), rect("back", 100, 0, 40, 60, true),
                      rect("right", 200, 0, 15, side_height), rect("left", 230, 0, 15, side_height)};
    boundaries = make_boundaries(pattern);
    const double h = side_height;
    corners[2] = corners[3] = {0, 15, 15 + h, 30 + h};
  }
};

const Seam* find(const std::vector<Seam>& seams, int a, int b) {
  for (const Seam& s : seams)
    if (s.panel_a == a && s.panel_b == b) return &s;
  return nullptr;
}

TEST(InsertUnsewnPanels, LetsTheSidePanelsIntoTheSideSeams) {
  FourPanels f;
  ASSERT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 2);
  ASSERT_EQ(f.seams.size(), 4u);
  // The first side panel takes the first seam (front's low-x side with back's high-x side): the
  // front's low-x side meets its high-x side (the right one, running up: start meets end), the
  // back's high-x side its low-x side (both running down: start meets start).
  const Seam* fr = find(f.seams, 0, 2);
  const Seam* br = find(f.seams, 1, 2);
  ASSERT_NE(fr, nullptr);
  ASSERT_NE(br, nullptr);
  EXPECT_NEAR(fr->a.start_cm, 140, 1e-9);
  EXPECT_NEAR(fr->b.start_cm, 15, 1e-9);
  EXPECT_NEAR(fr->b.length_cm, 59, 1e-9);
  EXPECT_TRUE(fr->reversed);
  EXPECT_NEAR(br->a.start_cm, 100, 1e-9);
  EXPECT_NEAR(br->b.start_cm, 89, 1e-9);
  EXPECT_FALSE(br->reversed);
  // The second one the other seam: the front's high-x side with its low-x side.
  const Seam* fl = find(f.seams, 0, 3);
  const Seam* bl = find(f.seams, 1, 3);
  ASSERT_NE(fl, nullptr);
  ASSERT_NE(bl, nullptr);
  EXPECT_NEAR(fl->a.start_cm, 40, 1e-9);
  EXPECT_NEAR(fl->b.start_cm, 89, 1e-9);
  EXPECT_TRUE(fl->reversed);
  EXPECT_NEAR(bl->a.start_cm, 0, 1e-9);
  EXPECT_NEAR(bl->b.start_cm, 15, 1e-9);
  EXPECT_FALSE(bl->reversed);
  EXPECT_EQ(find(f.seams, 0, 1), nullptr);  // the front and the back no longer meet
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);  // nothing left
}

TEST(InsertUnsewnPanels, OnlyWhereAllFourSidesAgreeInLength) {
  FourPanels f(50);  // side panels 50 high against 60 cm side seams
  const std::vector<Seam> before = f.seams;
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
  EXPECT_EQ(f.seams.size(), before.size());
}

TEST(InsertUnsewnPanels, OnlyEligiblePanels) {
  FourPanels f;
  f.skirts = {true, true, false, false};
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
  f.skirts = {false, true, true, true};  // nor into a seam of a panel that is not
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
}

TEST(InsertUnsewnPanels, NotIntoASeamOfItsOwnCopies) {
  // A third front (a copy of the front) is no side panel: a cuff of four copies left over is not
  // let into the tube the other two make.
  FourPanels f;
  f.pattern.panels[2] = rect("front2", 200, 0, 40, 60);
  f.pattern.panels[3] = rect("front3", 250, 0, 40, 60);
  f.boundaries = make_boundaries(f.pattern);
  f.corners[2] = f.corners[3] = {0, 40, 100, 140};
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
}

TEST(InsertUnsewnPanels, OnlyIntoATwoPanelTube) {
  // The front and the back sewn at one side only (a seam of a ring of gores, say): no room.
  FourPanels f;
  f.seams.pop_back();
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
  EXPECT_EQ(f.seams.size(), 1u);
}

TEST(InsertUnsewnPanels, OnlyAPairOfCopies) {
  // One side panel already sewn (its top to the front's waist): the other, alone, is no side
  // panel of this tube (a tier piece whose partner was sewn elsewhere).
  FourPanels f;
  f.seams.push_back(make_seam(2, 74, 15, 0, 100, 15));
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
  EXPECT_EQ(f.seams.size(), 3u);
}

TEST(InsertUnsewnPanels, SewnPanelsStay) {
  FourPanels f;
  f.seams.push_back(make_seam(2, 74, 15, 3, 74, 15));  // the side panels' tops sewn to each other
  EXPECT_EQ(insert_unsewn_panels(f.seams, f.boundaries, f.corners, f.skirts), 0);
  EXPECT_EQ(f.seams.size(), 3u);
}

}  // namespace
}  // namespace seamnet
