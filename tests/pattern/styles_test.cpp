// Godet inserts and tiers built from a skirt (styles.h).
#include "seamnet/pattern/styles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_patterns.h"
#include "seamnet/geometry/boundary.h"
#include "seamnet/seams/seam.h"

namespace seamnet {
namespace {

using testing_patterns::rect;

double edge_length(const Pattern& p, const EdgeRef& r) {
  return p.panels[static_cast<size_t>(r.panel)].edges[static_cast<size_t>(r.edge)].curve.length();
}

const Curve& edge_curve(const Pattern& p, const EdgeRef& r) {
  return p.panels[static_cast<size_t>(r.panel)].edges[static_cast<size_t>(r.edge)].curve;
}

// A two-panel skirt as GarmentCode draws one: the front counter-clockwise (hem = edge 0), the back
// mirrored, clockwise (hem = edge 3); sewn at both sides, the waists and hems free.
Pattern skirt() {
  Pattern p;
  p.panels = {rect("skirt_front", 0, 0, 50, 60), rect("skirt_back", 0, 0, 50, 60, /*clockwise=*/true)};
  p.stitches = {{EdgeRef{0, 1}, EdgeRef{1, 2}, false}, {EdgeRef{0, 3}, EdgeRef{1, 0}, false}};
  return p;
}

TEST(SkirtHem, IsTheLowestLongFreeEdgeOfASkirtPanel) {
  Pattern p = skirt();
  EXPECT_EQ(skirt_hem(p, 0), 0);
  EXPECT_EQ(skirt_hem(p, 1), 3);
  p.panels[0].name = "left_ftorso";  // not a skirt
  EXPECT_FALSE(skirt_hem(p, 0).has_value());
}

TEST(AddGodets, SewsATriangleIntoEachVCutWithSidesOfEqualLength) {
  const Pattern p = skirt();
  GodetOptions o;
  o.min_inserts = o.max_inserts = 2;
  o.seed = 7;
  const StyledPattern g = add_godets(p, o);
  ASSERT_EQ(g.added, 4);
  ASSERT_EQ(g.pattern.panels.size(), 6u);
  ASSERT_EQ(g.pattern.stitches.size(), 10u);
  EXPECT_EQ(g.pattern.panels[2].name, "godet_skirt_front_0");
  // The hem became piece, cut side, cut side, piece, cut side, cut side, piece; the side stitches
  // moved with their edges.
  EXPECT_EQ(g.pattern.panels[0].edges.size(), 10u);
  const Curve& side = edge_curve(g.pattern, g.pattern.stitches[0].a);
  EXPECT_EQ(g.pattern.stitches[0].a.edge, 7);
  EXPECT_LT((side.start() - Vec2(50, 0)).norm(), 1e-9);
  EXPECT_LT((side.end() - Vec2(50, 60)).norm(), 1e-9);
  EXPECT_EQ(g.pattern.stitches[1].b, (EdgeRef{1, 0}));  // the back's edges before its hem stay
  for (size_t i = 2; i < g.pattern.stitches.size(); ++i) {
    const Stitch& st = g.pattern.stitches[i];
    EXPECT_NEAR(edge_length(g.pattern, st.a), edge_length(g.pattern, st.b), 1e-9) << "stitch " << i;
    EXPECT_FALSE(st.right_wrong);
    // The default stitch (the end of the cut side meets the start of the insert side) joins the
    // apexes, which the insert is drawn at.
    const Curve &ca = edge_curve(g.pattern, st.a), &cb = edge_curve(g.pattern, st.b);
    EXPECT_LT(std::min((ca.end() - cb.start()).norm(), (ca.start() - cb.end()).norm()), 1e-9);
    const Panel& insert = g.pattern.panels[static_cast<size_t>(st.b.panel)];
    const Panel& base = g.pattern.panels[static_cast<size_t>(st.a.panel)];
    EXPECT_EQ(insert.signed_area() > 0, base.signed_area() > 0) << "the insert keeps its panel's loop direction";
    EXPECT_EQ(insert.translation, base.translation);
  }
  // The apexes lie inside the panel, the hem's pieces on the hem; the outline stays closed.
  for (const Panel& panel : g.pattern.panels) EXPECT_NO_THROW(validate_panel(panel));
  for (int k = 1; k < 7; k += 3) EXPECT_GT(g.pattern.panels[0].edges[static_cast<size_t>(k)].curve.end().y(), 5.0);
  // An insert's base is wider than its cut: it flares the hem.
  const Panel& ins = g.pattern.panels[2];
  const double cut_width = (g.pattern.panels[0].edges[2].curve.end() - g.pattern.panels[0].edges[1].curve.start()).norm();
  EXPECT_GT(ins.edges[2].curve.length(), cut_width * 1.2);
  EXPECT_NO_THROW(seams_from_stitches(g.pattern, make_boundaries(g.pattern)));
  // The same seed gives the same pattern.
  EXPECT_EQ(add_godets(p, o).pattern.panels[3].vertices, g.pattern.panels[3].vertices);
}

TEST(AddGodets, LeavesPatternsWithoutSkirtsAlone) {
  Pattern p = skirt();
  p.panels[0].name = "left_ftorso";
  p.panels[1].name = "right_ftorso";
  const StyledPattern g = add_godets(p);
  EXPECT_EQ(g.added, 0);
  EXPECT_EQ(g.pattern.panels.size(), 2u);
  EXPECT_EQ(g.pattern.stitches.size(), 2u);
}

TEST(AddTiers, SewsGatheredTiersUnderTheHemsAndTheirSidesLikeThePanelsAbove) {
  const Pattern p = skirt();
  TierOptions o;
  o.min_tiers = o.max_tiers = 2;
  o.gather_probability = 1.0;
  o.seed = 3;
  const StyledPattern t = add_tiers(p, o);
  ASSERT_EQ(t.added, 4);
  ASSERT_EQ(t.pattern.panels.size(), 6u);
  ASSERT_EQ(t.pattern.stitches.size(), 10u);  // 2 sides + per tier 2 tops and 2 sides
  EXPECT_EQ(t.pattern.panels[2].name, "skirt_front_tier0");
  EXPECT_EQ(t.pattern.panels[4].name, "skirt_front_tier1");
  // Tier 0's tops: gathered, both by the same factor, sewn to the hems.
  const Stitch& top = t.pattern.stitches[2];
  EXPECT_EQ(top.a, (EdgeRef{0, 0}));
  EXPECT_EQ(top.b, (EdgeRef{2, 0}));
  const double ruffle = edge_length(t.pattern, top.b) / 50.0;
  EXPECT_GE(ruffle, 1.1);
  EXPECT_LE(ruffle, 1.7);
  EXPECT_NEAR(edge_length(t.pattern, t.pattern.stitches[3].b) / 50.0, ruffle, 1e-9);
  for (const Stitch& st : t.pattern.stitches) {
    EXPECT_FALSE(st.right_wrong);  // every side pair here meets at opposite corners
    // Sewn sides are equally long, and the default stitch joins the end of one to the start of the other.
    if (st.a.edge % 2 == 1 && st.a.panel >= 2) {
      EXPECT_NEAR(edge_length(t.pattern, st.a), edge_length(t.pattern, st.b), 1e-9);
    }
  }
  for (size_t i = 2; i < t.pattern.panels.size(); ++i) {
    const Panel& tier = t.pattern.panels[i];
    EXPECT_NO_THROW(validate_panel(tier));
    EXPECT_EQ(tier.signed_area() > 0, t.pattern.panels[i % 2].signed_area() > 0) << tier.name;
  }
  EXPECT_NO_THROW(seams_from_stitches(t.pattern, make_boundaries(t.pattern)));
}

TEST(AddTiers, NeedsBothSidesOfEveryHemSewn) {
  Pattern p = skirt();
  p.stitches.pop_back();  // a slit on one side
  const StyledPattern t = add_tiers(p);
  EXPECT_EQ(t.added, 0);
  EXPECT_EQ(t.pattern.panels.size(), 2u);
  EXPECT_EQ(t.pattern.stitches.size(), 1u);
}

TEST(AddTiers, SkirtLevelsShareOneDepthAndGatherEveryLevelByOneRuffle) {
  const Pattern p = skirt();
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    TierOptions o = skirt_levels_options(seed);
    const StyledPattern t = add_tiers(p, o);
    ASSERT_GE(t.added, 2) << "seed " << seed;
    ASSERT_LE(t.added, 10) << "seed " << seed;
    ASSERT_EQ(t.added % 2, 0);
    const int levels = t.added / 2;
    // Tier k of the front is panel 2 + 2k; its top (edge 0) is sewn to the hem above.
    double ruffle = 0, depth = 0;
    for (int k = 0; k < levels; ++k) {
      const Panel& tier = t.pattern.panels[static_cast<size_t>(2 + 2 * k)];
      const Panel& above = t.pattern.panels[static_cast<size_t>(k == 0 ? 0 : 2 * k)];
      const double hem_above = k == 0 ? 50.0 : above.edges[2].curve.length();
      const double r = tier.edges[0].curve.length() / hem_above;
      const double d = tier.edges[1].curve.length();
      if (k == 0) {
        ruffle = r;
        depth = d;
        EXPECT_GE(ruffle, 1.0);
        EXPECT_LE(ruffle, 1.7);
        EXPECT_GE(depth, 5.0 - 1e-9);
        EXPECT_LE(depth, 60.0 / levels + 1e-9 + 5.0);
      }
      EXPECT_NEAR(r, ruffle, 1e-9) << "seed " << seed << " level " << k;
      EXPECT_GE(d, depth - 1e-9);          // straight sides: at least the depth, a little more where they flare
      EXPECT_LE(d, 1.04 * depth + 1e-9) << "seed " << seed << " level " << k;
    }
    EXPECT_NO_THROW(seams_from_stitches(t.pattern, make_boundaries(t.pattern)));
  }
}

TEST(AddTiers, SkirtLevelsBuildOnTwoPanelSkirtsOnly) {
  // Four panels in a ring, each sewn to its neighbours, as SkirtManyPanels draws them.
  Pattern p;
  for (int k = 0; k < 4; ++k) p.panels.push_back(rect("skirt_panel_" + std::to_string(k), 0, 0, 30, 60));
  for (int k = 0; k < 4; ++k) p.stitches.push_back({EdgeRef{k, 1}, EdgeRef{(k + 1) % 4, 3}, false});
  ASSERT_GT(add_tiers(p, TierOptions{}).added, 0);  // plain tiers take any number of panels
  const StyledPattern t = add_tiers(p, skirt_levels_options(3));
  EXPECT_EQ(t.added, 0);
  EXPECT_EQ(t.pattern.panels.size(), 4u);
  EXPECT_GT(add_tiers(skirt(), skirt_levels_options(3)).added, 0);
}

TEST(AddGodetSkirt, FillsTheHemsWithCutsAndSewsOneInsertPieceIntoEach) {
  const Pattern p = skirt();
  GodetSkirtOptions o;
  o.min_inserts = o.max_inserts = 2;
  o.min_width_cm = o.max_width_cm = 20;
  o.min_depth_cm = o.max_depth_cm = 20;
  o.max_gap_cm = 4;
  o.seed = 3;
  const StyledPattern g = add_godet_skirt(p, o);
  ASSERT_EQ(g.added, 4);
  ASSERT_EQ(g.pattern.panels.size(), 6u);
  ASSERT_EQ(g.pattern.stitches.size(), 10u);
  // Every insert the same piece: GarmentCode's (0, 0) → (10, 20) → (20, 0), clockwise.
  const Panel& first = g.pattern.panels[2];
  for (size_t i = 2; i < 6; ++i) {
    const Panel& ins = g.pattern.panels[i];
    ASSERT_EQ(ins.vertices.size(), 3u);
    EXPECT_LT(ins.signed_area(), 0.0);
    for (size_t v = 0; v < 3; ++v)
      EXPECT_LT(((ins.vertices[v] - ins.vertices[0]) - (first.vertices[v] - first.vertices[0])).norm(), 1e-9);
  }
  EXPECT_LT((first.vertices[1] - first.vertices[0] - Vec2(10, 20)).norm(), 1e-9);
  // The cuts fill the hem: two cuts (L − 2 gap) / 2 wide, gaps of at most 4 cm between them.
  const Panel& front = g.pattern.panels[0];
  ASSERT_EQ(front.edges.size(), 10u);  // piece, cut, cut, piece, cut, cut, piece, then the rest
  for (int k : {1, 4}) {
    const double width = (front.edges[static_cast<size_t>(k + 1)].curve.end() - front.edges[static_cast<size_t>(k)].curve.start()).norm();
    EXPECT_GE(width, 21.0 - 1e-9);
    EXPECT_LE(width, 25.0);
  }
  for (size_t i = 2; i < g.pattern.stitches.size(); ++i) {
    const Stitch& st = g.pattern.stitches[i];
    EXPECT_NEAR(edge_length(g.pattern, st.a), edge_length(g.pattern, st.b), 1e-9) << "stitch " << i;
    EXPECT_NEAR(edge_length(g.pattern, st.b), std::hypot(10.0, 20.0), 1e-9);
    // Hem end meets hem end: start meets start exactly where both sides run the same way up.
    const Curve &ca = edge_curve(g.pattern, st.a), &cb = edge_curve(g.pattern, st.b);
    EXPECT_EQ(st.right_wrong, (ca.start().y() < ca.end().y()) == (cb.start().y() < cb.end().y())) << "stitch " << i;
  }
  for (const Panel& panel : g.pattern.panels) EXPECT_NO_THROW(validate_panel(panel));
  EXPECT_NO_THROW(seams_from_stitches(g.pattern, make_boundaries(g.pattern)));
}

TEST(AddGodetSkirt, OnlyStraightLevelHemsWithoutSlits) {
  // A curved hem (a circle skirt's): no GodetSkirt base.
  Pattern curved = skirt();
  Edge& hem = curved.panels[0].edges[0];
  hem.curve = Curve::quadratic(hem.curve.start(), {25, -8}, hem.curve.end());
  EXPECT_EQ(add_godet_skirt(curved).added, 0);
  // A slit: the front's right side unsewn for its lowest 10 cm.
  Pattern slit = skirt();
  slit.panels[0] = testing_patterns::polygon("skirt_front", {{0, 0}, {50, 0}, {50, 10}, {50, 60}, {0, 60}});
  slit.stitches = {{EdgeRef{0, 2}, EdgeRef{1, 2}, false}, {EdgeRef{0, 4}, EdgeRef{1, 0}, false}};
  const StyledPattern g = add_godet_skirt(slit);
  EXPECT_EQ(g.added, 0);
  EXPECT_EQ(g.pattern.panels.size(), 2u);
  // No skirt at all.
  Pattern torso = skirt();
  torso.panels[0].name = "left_ftorso";
  torso.panels[1].name = "right_ftorso";
  EXPECT_EQ(add_godet_skirt(torso).added, 0);
}

TEST(AddStyle, IsTheBuilderWithDefaultOptionsAndTheSeed) {
  const Pattern p = skirt();
  GodetOptions go;
  go.seed = 11;
  EXPECT_EQ(add_style(p, Style::kGodets, 11).pattern.panels.back().vertices, add_godets(p, go).pattern.panels.back().vertices);
  TierOptions to;
  to.seed = 11;
  EXPECT_EQ(add_style(p, Style::kTiers, 11).pattern.panels.back().vertices, add_tiers(p, to).pattern.panels.back().vertices);
  GodetSkirtOptions gs;
  gs.seed = 11;
  EXPECT_EQ(add_style(p, Style::kGodetSkirt, 11).pattern.panels.back().vertices,
            add_godet_skirt(p, gs).pattern.panels.back().vertices);
  EXPECT_EQ(add_style(p, Style::kLevels, 11).pattern.panels.back().vertices,
            add_tiers(p, skirt_levels_options(11)).pattern.panels.back().vertices);
}

}  // namespace
}  // namespace seamnet
