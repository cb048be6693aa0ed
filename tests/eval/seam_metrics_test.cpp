// Golden values for the Table-2 metrics, computed by hand in the comments.
#include <gtest/gtest.h>

#include "seamnet/eval/seam_metrics.h"

namespace seamnet {
namespace {

SeamMapObservation obs(int a, int b, bool truth, std::vector<float> p, std::vector<uint8_t> t, double L) {
  SeamMapObservation o;
  o.panel = a;
  o.partner = b;
  o.has_truth = truth;
  o.pixel_prob = p;
  o.pixel_truth = t;
  o.sample_prob = p;
  o.sample_truth = t;
  o.loop_length_cm = L;
  return o;
}

TEST(SeamMetrics, HandComputedGarment) {
  SeamMetrics m;
  // Panel 0, 4 samples of 10 cm each (L = 40).
  //  (0,1): predicted {0,1}, truth {0,1,2} → Dice 4/5, RLE |20 − 30| / 30 = 1/3.
  //  (0,2): predicted {1,3}, truth {3}     → Dice 2/3, RLE |20 − 10| / 10 = 1.
  //  sample 1 is claimed twice: overlap 1, claimed {0,1,3} = 3.
  //  (0,3): false pair predicted empty; (0,4): false pair with one sample on → empty rate 1/2.
  m.add_garment({obs(0, 1, true, {0.9f, 0.6f, 0.1f, 0.0f}, {1, 1, 1, 0}, 40),
                 obs(0, 2, true, {0.0f, 0.5f, 0.2f, 0.7f}, {0, 0, 0, 1}, 40),
                 obs(0, 3, false, {0.0f, 0.0f, 0.0f, 0.4f}, {0, 0, 0, 0}, 40)});
  m.add_garment({obs(5, 6, false, {0.0f, 0.9f}, {0, 0}, 10)});
  const auto s = m.compute();
  EXPECT_EQ(s.gt_pairs, 2);
  EXPECT_EQ(s.false_pairs, 2);
  EXPECT_EQ(s.garments, 2);
  EXPECT_NEAR(s.pixel_dice, (0.8 + 2.0 / 3) / 2, 1e-12);
  EXPECT_NEAR(s.arc_dice, s.pixel_dice, 1e-12);
  EXPECT_NEAR(s.rle, (1.0 / 3 + 1.0) / 2, 1e-12);
  // Garment 2 claims one sample (by the false pair): claimed 3 + 1, overlapping 1.
  EXPECT_EQ(s.claimed_samples, 4);
  EXPECT_EQ(s.overlap_samples, 1);
  EXPECT_NEAR(s.overlap_ratio, 0.25, 1e-12);
  EXPECT_NEAR(s.empty_rate, 0.5, 1e-12);
}

TEST(SeamMetrics, MismatchedSizesThrowAndEmptyIsZero) {
  SeamMetrics m;
  auto o = obs(0, 1, true, {0.5f}, {1}, 1);
  o.pixel_truth.push_back(0);
  EXPECT_THROW(m.add_garment({o}), std::exception);
  const auto s = SeamMetrics().compute();
  EXPECT_EQ(s.pixel_dice, 0.0);
  EXPECT_FALSE(format_seam_scores(s).empty());
}

}  // namespace
}  // namespace seamnet
