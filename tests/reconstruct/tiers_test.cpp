// stack_tiers: a skirt's tiers, two-panel tubes each, sewn top to hem in the order of their lengths.
#include "seamnet/reconstruct/tiers.h"

#include <gtest/gtest.h>

#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::make_seam;
using testing_patterns::rect;

std::vector<bool> clockwise_of(const std::vector<Boundary>& boundaries) {
  std::vector<bool> out;
  for (const Boundary& b : boundaries) out.push_back(b.is_clockwise());
  return out;
}

// Three tubes of a front (counter-clockwise: bottom [0, w], right side up, top right to left,
// left side down) and a back (clockwise, drawn mirrored: left side up, top left to right, right
// side down, bottom right to left): a base 30 high, then two tiers 10 high, each 1.3 times as
// wide as the one above. Only the side seams are sewn.
struct Stack {
  Pattern pattern;
  std::vector<Boundary> boundaries;
  std::vector<std::vector<double>> corners;
  std::vector<Seam> seams;
  std::vector<bool> eligible;
  std::vector<bool> clockwise;
  double width[3], height[3] = {30, 10, 10};
  explicit Stack(double back_share = 1.0) {
    double w = 40;
    for (int t = 0; t < 3; ++t, w *= 1.3) {
      width[t] = w;
      const double h = height[t], wf = w * (2 - back_share), wb = w * back_share;
      const int f = 2 * t, b = f + 1;
      pattern.panels.push_back(rect("front" + std::to_string(t), 0, 0, wf, h));
      pattern.panels.push_back(rect("back" + std::to_string(t), 0, 0, wb, h, true));
      corners.push_back({0, wf, wf + h, 2 * wf + h});
      corners.push_back({0, h, h + wb, 2 * h + wb});
      // front right ↔ back right, front left ↔ back left
      seams.push_back(make_seam(f, wf, h, b, h + wb, h, false));
      seams.push_back(make_seam(f, 2 * wf + h, h, b, 0, h, false));
    }
    boundaries = make_boundaries(pattern);
    eligible.assign(6, true);
    clockwise = clockwise_of(boundaries);
  }
  double front_w(int t) const { return pattern.panels[static_cast<size_t>(2 * t)].edges[0].curve.length(); }
  double back_w(int t) const { return pattern.panels[static_cast<size_t>(2 * t + 1)].edges[1].curve.length(); }
  BoundaryInterval front_hem(int t) const { return {0, front_w(t)}; }
  BoundaryInterval front_top(int t) const { return {front_w(t) + height[t], front_w(t)}; }
  BoundaryInterval back_hem(int t) const { return {2 * height[t] + back_w(t), back_w(t)}; }
  BoundaryInterval back_top(int t) const { return {height[t], back_w(t)}; }
};

const Seam* find(const std::vector<Seam>& seams, int a, int b) {
  for (const Seam& s : seams)
    if (s.panel_a == a && s.panel_b == b) return &s;
  return nullptr;
}

void expect_interval(const BoundaryInterval& got, const BoundaryInterval& want) {
  EXPECT_NEAR(got.start_cm, want.start_cm, 1e-6);
  EXPECT_NEAR(got.length_cm, want.length_cm, 1e-6);
}

TEST(StackTiers, SewsEachTiersTopToTheHemJustShorterFrontToFrontLeftToLeft) {
  Stack s;
  // The maps sewed the lowest tier's front top to the base's front hem.
  s.seams.push_back(make_seam(0, 0, 40, 4, s.front_w(2) + 10, s.front_w(2)));
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, s.clockwise), 2);
  EXPECT_EQ(s.seams.size(), 6u + 4u);
  EXPECT_EQ(find(s.seams, 0, 4), nullptr);
  for (int t = 0; t < 2; ++t) {
    const Seam* front = find(s.seams, 2 * t, 2 * t + 2);
    const Seam* back = find(s.seams, 2 * t + 1, 2 * t + 3);
    ASSERT_NE(front, nullptr) << "tier " << t;
    ASSERT_NE(back, nullptr) << "tier " << t;
    expect_interval(front->a, s.front_hem(t));
    expect_interval(front->b, s.front_top(t + 1));
    expect_interval(back->a, s.back_hem(t));
    expect_interval(back->b, s.back_top(t + 1));
    // The front's hem runs left to right, the top below it right to left: start meets end.
    EXPECT_TRUE(front->reversed);
    EXPECT_TRUE(back->reversed);  // the back's hem runs right to left, its top below left to right
  }
  // Nothing more to do the second time.
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, s.clockwise), 0);
}

TEST(StackTiers, WithoutLoopDirectionsMatchesPiecesByTheirShareOfTheLength) {
  Stack s(/*back_share=*/0.8);  // fronts 1.2 w wide, backs 0.8 w
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, {}), 2);
  ASSERT_NE(find(s.seams, 0, 2), nullptr);
  ASSERT_NE(find(s.seams, 1, 3), nullptr);
  // Without loop directions no piece is taken as mirrored: left meets left as drawn. The back's
  // hem runs right to left and the back's top below it left to right: start meets end.
  EXPECT_TRUE(find(s.seams, 1, 3)->reversed);
}

TEST(StackTiers, LeavesATopOnAPanelThatIsNoTierAndCutsSeamsOffTheStretchesItSews) {
  Stack s;
  // A bodice (not eligible) sewn to the base's top: that seam stays.
  s.pattern.panels.push_back(rect("bodice", 0, 0, 40, 40));
  s.boundaries = make_boundaries(s.pattern);
  s.corners.push_back({0, 40, 80, 120});
  s.eligible.push_back(false);
  s.clockwise.push_back(false);
  s.seams.push_back(make_seam(6, 0, 40, 0, 70, 40));
  // Tier 0's right side seam runs 2 cm past the corner onto the front's top and the back's hem.
  const double w1 = s.front_w(1);
  s.seams[2] = make_seam(2, w1, 12, 3, 10 + w1, 12, false);
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, s.clockwise), 2);
  const Seam* bodice = find(s.seams, 6, 0);
  ASSERT_NE(bodice, nullptr);
  expect_interval(bodice->b, s.front_top(0));
  const Seam* side = find(s.seams, 2, 3);
  ASSERT_NE(side, nullptr);
  expect_interval(side->a, {w1, 10});
  expect_interval(side->b, {10 + w1, 10});
  EXPECT_NE(find(s.seams, 0, 2), nullptr);
  EXPECT_NE(find(s.seams, 2, 4), nullptr);
}

TEST(StackTiers, PairsBandsWithUnsewnSidesByShapeAndSewsTheirSides) {
  Stack s;
  s.seams.erase(s.seams.begin() + 2, s.seams.begin() + 4);  // tier 0's sides missed
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, s.clockwise), 2);
  // Tier 0's front (counter-clockwise: right side [w, w + 10] up, left side [2w + 10, 2w + 20]
  // down) and back (clockwise, drawn mirrored: left side [0, 10] up, right side [w + 10, w + 20]
  // down): low x to low x, high to high, top to top.
  const double w = s.front_w(1);
  int sides = 0;
  for (const Seam& x : s.seams) {
    if (x.panel_a != 2 || x.panel_b != 3) continue;
    ++sides;
    if (x.a.start_cm < w + 1) {  // the front's right side, going up
      expect_interval(x.a, {w, 10});
      expect_interval(x.b, {w + 10, 10});  // the back's right side, going down
      EXPECT_TRUE(x.reversed);
    } else {
      expect_interval(x.a, {2 * w + 10, 10});
      expect_interval(x.b, {0, 10});
      EXPECT_TRUE(x.reversed);
    }
  }
  EXPECT_EQ(sides, 2);
  EXPECT_NE(find(s.seams, 0, 2), nullptr);
  EXPECT_NE(find(s.seams, 2, 4), nullptr);
}

TEST(StackTiers, AWaistbandOnASkirtThatNarrowsToItsHemStaysOnTop) {
  // A waistband (a tube of bands 6 high, 44 + 44 long) whose hem is sewn to the top of a
  // skirt whose hem is shorter than the waistband's top: the band is above the skirt, not under it.
  Stack s;
  Pattern p;
  p.panels = {s.pattern.panels[0], s.pattern.panels[1], rect("wb_front", 0, 0, 44, 6),
              rect("wb_back", 0, 0, 44, 6, true)};
  std::vector<std::vector<double>> corners{s.corners[0], s.corners[1], {0, 44, 50, 94}, {0, 6, 50, 56}};
  std::vector<Seam> seams{s.seams[0], s.seams[1], make_seam(2, 44, 6, 3, 50, 6, false),
                          make_seam(2, 94, 6, 3, 0, 6, false),
                          make_seam(2, 0, 44, 0, 70, 40), make_seam(3, 56, 44, 1, 30, 40)};
  const std::vector<Boundary> b = make_boundaries(p);
  const std::vector<bool> cw = clockwise_of(b);
  const size_t before = seams.size();
  EXPECT_EQ(stack_tiers(seams, b, corners, std::vector<bool>(4, true), cw), 0);
  EXPECT_EQ(seams.size(), before);
}

TEST(StackTiers, LeavesARingOfFourPanelsAlone) {
  // A four-panel skirt: front, right panel, back, left panel, each sewn at its sides to the next;
  // the front and the back are alike, and so are the two side panels, but none is in a tube.
  Pattern p;
  // The side panels are 35 wide: paired into tubes, the front and back's top (80) would fit the
  // side panels' hem (70).
  p.panels = {rect("front", 0, 0, 40, 60), rect("right", 0, 0, 35, 60), rect("back", 0, 0, 40, 60, true),
              rect("left", 0, 0, 35, 60)};
  const std::vector<Boundary> b = make_boundaries(p);
  std::vector<std::vector<double>> corners{{0, 40, 100, 140}, {0, 35, 95, 130}, {0, 60, 100, 160}, {0, 35, 95, 130}};
  std::vector<Seam> seams{make_seam(0, 40, 60, 1, 130, 60, false), make_seam(1, 35, 60, 2, 100, 60, false),
                          make_seam(2, 0, 60, 3, 35, 60, false), make_seam(3, 130, 60, 0, 140, 60, false)};
  const std::vector<bool> cw = clockwise_of(b);
  EXPECT_EQ(stack_tiers(seams, b, corners, std::vector<bool>(4, true), cw), 0);
  EXPECT_EQ(seams.size(), 4u);
}

TEST(StackTiers, TwoUnsewnNarrowPanelsAreNoTierAboveASkirt) {
  // A front and a back 20 × 60 sewn at both sides (a tube, top 40) and two narrow panels 15 × 60
  // with nothing sewn (a four-panel skirt's side panels): paired by shape their hem (30) would
  // fit the skirt's top, but their tops are shorter than their sides: they go round no body.
  Pattern p;
  p.panels = {rect("front", 0, 0, 20, 60), rect("back", 0, 0, 20, 60, true), rect("x1", 0, 0, 15, 60),
              rect("x2", 0, 0, 15, 60)};
  const std::vector<Boundary> b = make_boundaries(p);
  std::vector<std::vector<double>> corners{{0, 20, 80, 100}, {0, 60, 80, 140}, {0, 15, 75, 90}, {0, 15, 75, 90}};
  std::vector<Seam> seams{make_seam(0, 20, 60, 1, 80, 60, false), make_seam(0, 100, 60, 1, 0, 60, false)};
  const std::vector<bool> cw = clockwise_of(b);
  EXPECT_EQ(stack_tiers(seams, b, corners, std::vector<bool>(4, true), cw), 0);
  EXPECT_EQ(seams.size(), 2u);
}

TEST(StackTiers, NeedsTwoTubesOfBandsWhoseLengthsFit) {
  Stack s;
  const std::vector<Seam> before = s.seams;
  std::vector<bool> two(6, false);
  two[2] = two[3] = true;  // one tube only
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, two, s.clockwise), 0);
  TierStackOptions tight;
  tight.max_ruffle = 1.2;  // 1.3 is too much gathering
  EXPECT_EQ(stack_tiers(s.seams, s.boundaries, s.corners, s.eligible, s.clockwise, tight), 0);
  EXPECT_EQ(s.seams.size(), before.size());
}

}  // namespace
}  // namespace seamnet
