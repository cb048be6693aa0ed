// The hard rule, tested: what the networks see does not change when GarmentCode-style split
// vertices are added (bit for bit) or when the panels are listed in another order (permuted), and
// the ground truth lands where it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>

#include "seamnet/io/garmentcode.h"
#include "seamnet/raster/dataset.h"
#include "seamnet/raster/garment_input.h"
#include "test_patterns.h"

namespace seamnet::raster {
namespace {

const std::string kFixture = std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json";

// Splits every stitched edge at curve parameter t and rewrites the stitches so that they sew the
// halves (GarmentCode's default stitch pairs a's first half with b's second half).
Pattern split_stitched_edges(const Pattern& p, double t) {
  Pattern q = p;
  std::map<int, std::vector<int>> split;  // panel → stitched edges
  for (const Stitch& s : p.stitches) {
    split[s.a.panel].push_back(s.a.edge);
    split[s.b.panel].push_back(s.b.edge);
  }
  for (auto& [panel, edges] : split) {
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (auto it = edges.rbegin(); it != edges.rend(); ++it) q.panels[panel].split_edge(*it, t);
  }
  auto new_index = [&](int panel, int edge) {
    const std::vector<int>& e = split[panel];
    return edge + static_cast<int>(std::lower_bound(e.begin(), e.end(), edge) - e.begin());
  };
  q.stitches.clear();
  for (const Stitch& s : p.stitches) {
    int a0 = new_index(s.a.panel, s.a.edge), b0 = new_index(s.b.panel, s.b.edge);
    Stitch x = s, y = s;
    x.a.edge = a0;
    y.a.edge = a0 + 1;
    x.b.edge = s.right_wrong ? b0 : b0 + 1;
    y.b.edge = s.right_wrong ? b0 + 1 : b0;
    q.stitches.push_back(x);
    q.stitches.push_back(y);
  }
  return q;
}

Pattern permuted(const Pattern& p, const std::vector<int>& order) {
  // New panel i is old panel order[i].
  Pattern q = p;
  std::vector<int> where(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    q.panels[i] = p.panels[order[i]];
    where[order[i]] = static_cast<int>(i);
  }
  for (Stitch& s : q.stitches) {
    s.a.panel = where[s.a.panel];
    s.b.panel = where[s.b.panel];
  }
  return q;
}

bool same_floats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Everything a network sees of panel i of `a` must equal panel j of `b`, bit for bit.
void expect_same_panel_inputs(const GarmentInput& a, int i, const GarmentInput& b, int j) {
  const PanelRaster& ra = a.panels[i].raster;
  const PanelRaster& rb = b.panels[j].raster;
  EXPECT_TRUE(same_floats(ra.channels, rb.channels)) << "images of panel " << i;
  EXPECT_EQ(ra.descriptors.perimeter_cm, rb.descriptors.perimeter_cm);
  EXPECT_EQ(ra.descriptors.area_cm2, rb.descriptors.area_cm2);
  EXPECT_EQ(ra.descriptors.width_cm, rb.descriptors.width_cm);
  EXPECT_EQ(ra.descriptors.height_cm, rb.descriptors.height_cm);
  EXPECT_EQ(ra.descriptors.scale_px_per_cm, rb.descriptors.scale_px_per_cm);
  ASSERT_EQ(ra.samples.size(), rb.samples.size());
  for (size_t k = 0; k < ra.samples.size(); ++k) {
    EXPECT_EQ(ra.samples[k].sigma_cm, rb.samples[k].sigma_cm);
    EXPECT_EQ(ra.samples[k].x_px, rb.samples[k].x_px);
    EXPECT_EQ(ra.samples[k].y_px, rb.samples[k].y_px);
    EXPECT_EQ(ra.samples[k].pixel, rb.samples[k].pixel);
    // Stored positions are bookkeeping, not input: split edges move them by rounding only.
    EXPECT_NEAR(ra.samples[k].stored_cm, rb.samples[k].stored_cm, 1e-6);
  }
  ASSERT_EQ(a.panels[i].segments.size(), b.panels[j].segments.size());
  for (size_t k = 0; k < a.panels[i].segments.size(); ++k) {
    const auto& x = a.panels[i].segments[k];
    const auto& y = b.panels[j].segments[k];
    EXPECT_EQ(x.length_cm, y.length_cm);
    EXPECT_EQ(x.turning_rad, y.turning_rad);
    EXPECT_EQ(x.straightness, y.straightness);
    EXPECT_EQ(x.direction.x(), y.direction.x());
    EXPECT_EQ(x.direction.y(), y.direction.y());
  }
}

void expect_same_pair(const features::PairFeature& x, const features::PairFeature& y) {
  EXPECT_EQ(x.similarity, y.similarity);
  EXPECT_EQ(x.cos_theta, y.cos_theta);
  EXPECT_EQ(x.sin_theta, y.sin_theta);
  EXPECT_EQ(x.consistency, y.consistency);
  EXPECT_EQ(x.segment_a, y.segment_a);
  EXPECT_EQ(x.segment_b, y.segment_b);
}

void expect_split_invariant(const Pattern& p, double t) {
  Pattern q = split_stitched_edges(p, t);
  size_t edges_p = 0, edges_q = 0;
  for (const Panel& x : p.panels) edges_p += x.edges.size();
  for (const Panel& x : q.panels) edges_q += x.edges.size();
  ASSERT_GT(edges_q, edges_p);
  GarmentInput a = build_garment_input(p), b = build_garment_input(q);
  ASSERT_EQ(a.panel_count(), b.panel_count());
  EXPECT_EQ(a.uniform_scale_px_per_cm, b.uniform_scale_px_per_cm);
  for (int i = 0; i < a.panel_count(); ++i) {
    SCOPED_TRACE(p.panels[i].name);
    expect_same_panel_inputs(a, i, b, i);
  }
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (size_t k = 0; k < a.pairs.size(); ++k) expect_same_pair(a.pairs[k], b.pairs[k]);
  // The ground truth is the same seams (to rounding; not an input).
  EXPECT_EQ(a.targets.connectivity, b.targets.connectivity);
  EXPECT_EQ(a.targets.labels, b.targets.labels);
  ASSERT_EQ(a.targets.seams.size(), b.targets.seams.size());
  for (size_t k = 0; k < a.targets.seams.size(); ++k) {
    const SeamTarget& x = a.targets.seams[k];
    const SeamTarget& y = b.targets.seams[k];
    EXPECT_EQ(x.panel, y.panel);
    EXPECT_EQ(x.partner, y.partner);
    ASSERT_EQ(x.intervals.size(), y.intervals.size());
    for (size_t m = 0; m < x.intervals.size(); ++m) {
      EXPECT_NEAR(x.intervals[m].start_cm, y.intervals[m].start_cm, 1e-6);
      EXPECT_NEAR(x.intervals[m].length_cm, y.intervals[m].length_cm, 1e-6);
    }
  }
}

TEST(RasterGarment, SplitStitchedEdgesGiveBitIdenticalInputs) {
  Pattern p = read_garmentcode(kFixture);
  for (double t : {0.5, 0.37}) {
    SCOPED_TRACE(t);
    expect_split_invariant(p, t);
  }
}

TEST(RasterGarment, SplitInvarianceOnGarmentCodeExamples) {
  const std::string dir = std::string(SEAMNET_SHARED_DATA) + "/garmentcode-assets";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared data at " << dir;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    expect_split_invariant(read_garmentcode(e.path().string()), 0.5);
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(RasterGarment, PermutedPanelsGivePermutedInputs) {
  Pattern p = read_garmentcode(kFixture);
  std::vector<int> order = {2, 0, 1};
  Pattern q = permuted(p, order);
  GarmentInput a = build_garment_input(p), b = build_garment_input(q);
  EXPECT_EQ(a.uniform_scale_px_per_cm, b.uniform_scale_px_per_cm);
  const int n = a.panel_count();
  for (int i = 0; i < n; ++i) expect_same_panel_inputs(a, order[i], b, i);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) expect_same_pair(a.pair(order[i], order[j]), b.pair(i, j));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      EXPECT_EQ(a.targets.connectivity[order[i] * n + order[j]], b.targets.connectivity[i * n + j]);
}

TEST(RasterGarment, PermutedPanelsGivePermutedAugmentedInputs) {
  Pattern p = read_garmentcode(kFixture);
  std::vector<int> order = {1, 2, 0};
  GarmentInputOptions o;
  o.augment.rotate = o.augment.mirror = o.augment.scale = o.augment.jitter = true;
  o.augment.seed = 5;
  GarmentInput a = build_garment_input(p, o), b = build_garment_input(permuted(p, order), o);
  for (int i = 0; i < a.panel_count(); ++i) expect_same_panel_inputs(a, order[i], b, i);
}

TEST(RasterGarment, GroundTruthSeams) {
  Pattern p = read_garmentcode(kFixture);
  GarmentInput g = build_garment_input(p);
  const int front = p.panel_index("front"), back = p.panel_index("back"), wb = p.panel_index("wb");
  const int n = g.panel_count();
  auto conn = [&](int i, int j) { return g.targets.connectivity[i * n + j]; };
  EXPECT_EQ(conn(front, back), 1);
  EXPECT_EQ(conn(back, front), 1);
  EXPECT_EQ(conn(front, wb), 1);
  EXPECT_EQ(conn(back, wb), 1);
  EXPECT_EQ(conn(front, front), 0);  // the dart is a self seam, not connectivity
  bool dart = false;
  for (const SeamTarget& t : g.targets.seams) {
    if (t.panel == front && t.partner == front) {
      dart = true;
      ASSERT_EQ(t.intervals.size(), 2u);  // both legs
      double legs = std::hypot(2.0, 12.0);
      EXPECT_NEAR(t.intervals[0].length_cm, legs, 1e-9);
      EXPECT_NEAR(t.intervals[1].length_cm, legs, 1e-9);
    }
    // Seam pixels are boundary pixels of the panel.
    std::vector<uint8_t> img = seam_image(g, t);
    const PanelRaster& r = g.panels[t.panel].raster;
    int on = 0;
    for (size_t q = 0; q < img.size(); ++q)
      if (img[q]) {
        ++on;
        EXPECT_EQ(r.channel(kBoundary)[q], 1.0f);
      }
    EXPECT_GT(on, 0);
  }
  EXPECT_TRUE(dart);
  // The waistband's bottom was split at x = 30 (a seam end): canonically it is one straight piece.
  EXPECT_EQ(g.panels[wb].boundary.piece_count(), 4);
  EXPECT_EQ(g.panels[wb].segments.size(), 4u);
  // The wb seam to the back covers σ of the bottom's right 42 cm … as a canonical interval.
  for (const SeamTarget& t : g.targets.seams)
    if (t.panel == wb && t.partner == back) {
      ASSERT_EQ(t.intervals.size(), 1u);
      EXPECT_NEAR(t.intervals[0].length_cm, 42.0, 1e-9);
    }
}

TEST(RasterGarment, AugmentationIsSeededAndKeepsTargetsOnTheBoundary) {
  Pattern p = read_garmentcode(kFixture);
  GarmentInputOptions o;
  o.augment.rotate = o.augment.mirror = o.augment.scale = o.augment.jitter = true;
  o.augment.seed = 11;
  GarmentInput a = build_garment_input(p, o), b = build_garment_input(p, o);
  for (int i = 0; i < a.panel_count(); ++i) expect_same_panel_inputs(a, i, b, i);
  o.augment.seed = 12;
  GarmentInput c = build_garment_input(p, o);
  EXPECT_FALSE(same_floats(a.panels[0].raster.channels, c.panels[0].raster.channels));
  // A pure rotation keeps lengths and areas; pair orientations keep their consistency.
  GarmentInputOptions rot;
  rot.augment.rotate = true;
  rot.augment.seed = 3;
  GarmentInput r = build_garment_input(p, rot), plain = build_garment_input(p);
  EXPECT_NE(r.augmentation.angle_rad, 0.0);
  for (int i = 0; i < r.panel_count(); ++i) {
    EXPECT_NEAR(r.panels[i].raster.descriptors.perimeter_cm, plain.panels[i].raster.descriptors.perimeter_cm, 1e-9);
    EXPECT_NEAR(r.panels[i].raster.descriptors.area_cm2, plain.panels[i].raster.descriptors.area_cm2, 1e-9);
  }
  // Targets still lie on the (augmented) boundary with their lengths scaled along.
  for (const GarmentInput* g : {&a, &c, &r})
    for (const SeamTarget& t : g->targets.seams) {
      std::vector<uint8_t> img = seam_image(*g, t);
      const PanelRaster& pr = g->panels[t.panel].raster;
      for (size_t q = 0; q < img.size(); ++q)
        if (img[q]) ASSERT_EQ(pr.channel(kBoundary)[q], 1.0f);
    }
}

TEST(RasterGarment, MirroredGarmentFlipsPairSines) {
  Pattern p = read_garmentcode(kFixture);
  GarmentInputOptions o;
  o.augment.mirror = true;
  // Find a seed that mirrors (probability ½ each).
  GarmentInput m;
  for (uint64_t seed = 0; seed < 64; ++seed) {
    o.augment.seed = seed;
    m = build_garment_input(p, o);
    if (m.augmentation.mirrored) break;
  }
  ASSERT_TRUE(m.augmentation.mirrored);
  GarmentInput plain = build_garment_input(p);
  for (int i = 0; i < m.panel_count(); ++i) {
    EXPECT_NEAR(m.panels[i].raster.descriptors.area_cm2, plain.panels[i].raster.descriptors.area_cm2, 1e-9);
    EXPECT_EQ(m.panels[i].segments.size(), plain.panels[i].segments.size());
  }
}

// Per-panel mirroring (mirror_each): a panel flipped on its own keeps its size, its image is the
// mirror image, and its targets stay on its boundary. Mirror twins flip together (the draw is keyed
// by shape), so a left and a right piece never become two copies of one side.
TEST(RasterGarment, PanelsMirroredOnTheirOwnFlipTheirImagesAndTwinsTogether) {
  Pattern p = read_garmentcode(kFixture);
  GarmentInputOptions all;
  all.augment.mirror_each = 1.0;
  GarmentInput m = build_garment_input(p, all), plain = build_garment_input(p);
  EXPECT_EQ(m.augmentation.panels_mirrored, m.panel_count());
  EXPECT_FALSE(m.augmentation.mirrored);
  for (int i = 0; i < m.panel_count(); ++i) {
    EXPECT_NEAR(m.panels[i].raster.descriptors.perimeter_cm, plain.panels[i].raster.descriptors.perimeter_cm, 1e-9);
    EXPECT_NEAR(m.panels[i].raster.descriptors.area_cm2, plain.panels[i].raster.descriptors.area_cm2, 1e-9);
    const int r = m.panels[i].raster.res_px;
    const float* a = m.panels[i].raster.channel(kMask);
    const float* b = plain.panels[i].raster.channel(kMask);
    int differ = 0, on = 0;
    for (int y = 0; y < r; ++y)
      for (int x = 0; x < r; ++x) {
        on += b[y * r + x] > 0;
        differ += a[y * r + x] != b[y * r + (r - 1 - x)];
      }
    EXPECT_LT(differ, on / 50) << "panel " << i;
  }
  for (const SeamTarget& t : m.targets.seams) {
    std::vector<uint8_t> img = seam_image(m, t);
    const PanelRaster& pr = m.panels[t.panel].raster;
    for (size_t q = 0; q < img.size(); ++q)
      if (img[q]) ASSERT_EQ(pr.channel(kBoundary)[q], 1.0f);
  }

  Pattern twins;
  twins.panels = {testing_patterns::polygon("left", {{0, 0}, {10, 0}, {3, 8}}),
                  testing_patterns::polygon("right", {{0, 0}, {-10, 0}, {-3, 8}})};
  GarmentInputOptions half;
  half.targets = false;
  half.augment.mirror_each = 0.5;
  std::set<int> counts;
  for (uint64_t seed = 0; seed < 32; ++seed) {
    half.augment.seed = seed;
    GarmentInput g = build_garment_input(twins, half);
    counts.insert(g.augmentation.panels_mirrored);
    // Still mirror images of each other: never two equal masks.
    EXPECT_FALSE(same_floats(g.panels[0].raster.channels, g.panels[1].raster.channels)) << "seed " << seed;
  }
  EXPECT_EQ(counts, (std::set<int>{0, 2}));
}

TEST(RasterGarment, TargetsCanBeSwitchedOff) {
  Pattern p = read_garmentcode(kFixture);
  GarmentInputOptions o;
  o.targets = false;
  GarmentInput g = build_garment_input(p, o);
  EXPECT_TRUE(g.targets.labels.empty());
  EXPECT_TRUE(g.targets.seams.empty());
  EXPECT_EQ(g.pairs.size(), 9u);
}

// Identical cuffs (a rectangle and a translated, clockwise copy) are interchangeable; a chiral
// triangle and its mirror image are not (the network can tell left from right), nor is a
// rectangle 2 mm taller. The cache form groups the same way.
TEST(RasterGarment, InterchangeablePanelsAreTheIdenticalOnes) {
  Pattern p;
  p.panels = {testing_patterns::rect("cuff_a", 0, 0, 20, 6),
              testing_patterns::polygon("tri", {{0, 0}, {10, 0}, {3, 8}}),
              testing_patterns::rect("cuff_b", 40, 17, 20, 6, /*clockwise=*/true),
              testing_patterns::polygon("tri_mirror", {{50, 0}, {47, 8}, {40, 0}}),
              testing_patterns::rect("taller", 0, 30, 20, 6.2)};
  GarmentInputOptions o;
  o.raster.res_px = 32;
  o.raster.samples = 64;
  o.targets = false;
  const GarmentInput in = build_garment_input(p, o);
  const std::vector<int> expected = {0, 1, 0, 2, 3};
  EXPECT_EQ(interchangeable_panels(in), expected);
  o.targets = true;
  const CachedGarment cached = encode_garment(build_garment_input(p, o), "g", "t");
  EXPECT_EQ(interchangeable_panels(cached), expected);
}

}  // namespace
}  // namespace seamnet::raster
