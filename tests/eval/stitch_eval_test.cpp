// panel_name_kind: the kind of piece a GarmentCode panel name names (eval stitches --by-names);
// the per-garment missed and false panel pairs of evaluate_stitch_predictor.
#include "seamnet/eval/stitch_eval.h"

#include <gtest/gtest.h>

#include "seamnet/io/load.h"

namespace seamnet {
namespace {

TEST(PanelNameKind, DropsSidesFrontBackMarksAndNumbers) {
  EXPECT_EQ(panel_name_kind("left_sleeve_f"), "sleeve");
  EXPECT_EQ(panel_name_kind("right_sleeve_b"), "sleeve");
  EXPECT_EQ(panel_name_kind("sl_right_cuff_skirt_b"), "sl_cuff_skirt");
  EXPECT_EQ(panel_name_kind("pant_f_l"), "pant");
  EXPECT_EQ(panel_name_kind("pant_l_cuff_f"), "pant_cuff");
  EXPECT_EQ(panel_name_kind("right_ftorso"), "torso");
  EXPECT_EQ(panel_name_kind("left_btorso"), "torso");
  EXPECT_EQ(panel_name_kind("skirt_panel_3"), "skirt_panel");
  EXPECT_EQ(panel_name_kind("right_collar_front"), "collar_front");
  EXPECT_EQ(panel_name_kind("wb_back"), "wb_back");
  // Nothing but marks: the name itself.
  EXPECT_EQ(panel_name_kind("left"), "left");
  EXPECT_EQ(panel_name_kind("b"), "b");
  EXPECT_EQ(panel_name_kind("panel_0"), "panel");
  EXPECT_EQ(panel_name_kind(""), "");
}

// A predictor that returns the ground truth without the seams between panels 0 and 1 of what it is
// given (the file's order, or the anonymised one).
std::vector<Seam> truth_without_first_pair(const Pattern& pattern, const std::vector<Boundary>& boundaries,
                                           const Pattern& truth) {
  (void)pattern;
  std::vector<Seam> out;
  for (const Seam& s : seams_from_stitches(truth, boundaries))
    if (!((s.panel_a == 0 && s.panel_b == 1) || (s.panel_a == 1 && s.panel_b == 0))) out.push_back(s);
  return out;
}

TEST(EvaluateStitchPredictor, NamesEachGarmentsMissedPairs) {
  const std::string file = std::string(SEAMNET_TEST_DATA) + "/raster/skirt_dart.json";
  StitchEvalOptions options;
  options.threads = 1;
  options.by_names = true;
  const StitchEvalResult r = evaluate_stitch_predictor({file}, truth_without_first_pair, options);
  ASSERT_EQ(r.per_garment_pairs.size(), 1u);
  EXPECT_EQ(r.per_garment_pairs[0].first, file);
  const auto& errors = r.per_garment_pairs[0].second;
  ASSERT_EQ(errors.missed.size(), 1u);  // front (0) – back (1), the lower name first
  EXPECT_EQ(errors.missed[0], std::make_pair(std::string("back"), std::string("front")));
  EXPECT_TRUE(errors.false_pairs.empty());
  // Anonymised, the pair is still named by the file's names: one of the file's three sewn pairs.
  options.anonymise_seed = 1;
  const StitchEvalResult a = evaluate_stitch_predictor({file}, truth_without_first_pair, options);
  ASSERT_EQ(a.per_garment_pairs.size(), 1u);
  ASSERT_EQ(a.per_garment_pairs[0].second.missed.size(), 1u);
  const auto& [lo, hi] = a.per_garment_pairs[0].second.missed[0];
  EXPECT_LT(lo, hi);
  for (const std::string& name : {lo, hi}) EXPECT_TRUE(name == "front" || name == "back" || name == "wb") << name;
  // Without by_names nothing is listed.
  options.by_names = false;
  EXPECT_TRUE(evaluate_stitch_predictor({file}, truth_without_first_pair, options).per_garment_pairs.empty());
}

}  // namespace
}  // namespace seamnet
