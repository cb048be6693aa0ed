// The pattern as held-out evaluations give it (pattern.h `anonymised`).
#include <gtest/gtest.h>

#include <set>

#include "test_patterns.h"
#include "seamnet/pattern/pattern.h"

namespace seamnet {
namespace {

using testing_patterns::rect;

Pattern labelled_pattern() {
  Pattern p;
  for (int i = 0; i < 6; ++i) {
    Panel panel = rect("piece_" + std::to_string(i), 0, 0, 10 + i, 20);
    panel.extra["label"] = "body";
    panel.edges[0].extra["label"] = "hem";
    panel.translation = Vec3(1, 2, 3 + i);
    panel.rotation_deg = Vec3(0, 180, 0);
    p.panels.push_back(panel);
  }
  p.stitches.push_back({{0, 1}, {3, 3}, false});
  p.stitches.push_back({{5, 0}, {2, 2}, true});
  p.extra["pattern"] = {{"panel_order", {"piece_0", "piece_1", "piece_2", "piece_3", "piece_4", "piece_5"}}};
  return p;
}

TEST(Anonymised, ShufflesRenamesAndDropsWhatRealPatternsLack) {
  const Pattern in = labelled_pattern();
  std::vector<int> original;
  const Pattern out = anonymised(in, 42, &original);
  ASSERT_EQ(out.panels.size(), in.panels.size());
  ASSERT_EQ(original.size(), in.panels.size());
  EXPECT_EQ(std::set<int>(original.begin(), original.end()).size(), in.panels.size());  // a permutation
  bool moved = false;
  for (size_t k = 0; k < out.panels.size(); ++k) {
    const Panel& a = out.panels[k];
    const Panel& b = in.panels[static_cast<size_t>(original[k])];
    moved = moved || original[k] != static_cast<int>(k);
    EXPECT_EQ(a.name, "panel_" + std::to_string(k));
    EXPECT_FALSE(a.extra.contains("label"));
    EXPECT_FALSE(a.edges[0].extra.contains("label"));
    EXPECT_EQ(a.translation, Vec3::Zero());
    EXPECT_EQ(a.rotation_deg, Vec3::Zero());
    EXPECT_EQ(a.vertices, b.vertices);  // geometry as it was
    EXPECT_EQ(a.edges.size(), b.edges.size());
  }
  EXPECT_TRUE(moved);
  // Stitches follow their panels.
  ASSERT_EQ(out.stitches.size(), 2u);
  for (size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(original[static_cast<size_t>(out.stitches[s].a.panel)], in.stitches[s].a.panel);
    EXPECT_EQ(original[static_cast<size_t>(out.stitches[s].b.panel)], in.stitches[s].b.panel);
    EXPECT_EQ(out.stitches[s].a.edge, in.stitches[s].a.edge);
    EXPECT_EQ(out.stitches[s].right_wrong, in.stitches[s].right_wrong);
  }
  EXPECT_EQ(out.extra["pattern"]["panel_order"][0], "panel_0");
  // Deterministic per seed; another seed, another order.
  std::vector<int> again, other;
  anonymised(in, 42, &again);
  anonymised(in, 43, &other);
  EXPECT_EQ(again, original);
  EXPECT_NE(other, original);
}

TEST(Anonymised, EachFileItsOwnSeedTheSameEveryRun) {
  // FNV-1a over the name from the run seed times the golden ratio: these values are what every
  // earlier `eval stitches --anonymise 1` scored, so they must not change.
  EXPECT_EQ(anonymise_seed_for_file(1, "a.json"), anonymise_seed_for_file(1, "a.json"));
  EXPECT_NE(anonymise_seed_for_file(1, "a.json"), anonymise_seed_for_file(1, "b.json"));
  EXPECT_NE(anonymise_seed_for_file(1, "a.json"), anonymise_seed_for_file(2, "a.json"));
  uint64_t h = 0x9E3779B97F4A7C15ull;
  for (unsigned char ch : std::string("rand_X.json")) h = (h ^ ch) * 0x100000001B3ull;
  EXPECT_EQ(anonymise_seed_for_file(1, "rand_X.json"), h);
}

}  // namespace
}  // namespace seamnet
