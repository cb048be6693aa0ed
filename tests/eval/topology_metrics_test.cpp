// Golden values for the Table-1 metrics, computed by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "seamnet/eval/topology_metrics.h"

namespace seamnet {
namespace {

TEST(TopologyMetrics, HandComputedPairScores) {
  TopologyMetrics m(3);
  // Sorted: 0.9 T, 0.8 F, 0.7 T, 0.3 F, 0.2 T (3 positives).
  // Cut after 0.2: P = 3/5, R = 1, F1 = 0.75 (the best; after 0.7 F1 = 2/3).
  // AP = (1 + 2/3 + 3/5) / 3.  At t = 0.5: tp 2, fp 1 → F1 = 2/3.
  for (auto [s, c] : {std::pair{0.7f, true}, {0.2f, true}, {0.9f, true}, {0.3f, false}, {0.8f, false}})
    m.add_pair(s, c);
  const auto s = m.compute();
  EXPECT_EQ(s.pairs, 5);
  EXPECT_EQ(s.positive_pairs, 3);
  EXPECT_NEAR(s.f1, 0.75, 1e-12);
  EXPECT_FLOAT_EQ(static_cast<float>(s.threshold), 0.2f);
  EXPECT_NEAR(s.precision, 0.6, 1e-12);
  EXPECT_NEAR(s.recall, 1.0, 1e-12);
  EXPECT_NEAR(s.average_precision, (1.0 + 2.0 / 3 + 0.6) / 3, 1e-12);
  EXPECT_NEAR(s.f1_at_half, 2.0 / 3, 1e-12);
}

TEST(TopologyMetrics, TiedScoresFormOneBlock) {
  TopologyMetrics m(2);
  m.add_pair(0.5f, true);
  m.add_pair(0.5f, false);
  const auto s = m.compute();
  EXPECT_NEAR(s.average_precision, 0.5, 1e-12);  // not 1.0, whatever the input order
  EXPECT_NEAR(s.f1, 2 * 0.5 * 1 / 1.5, 1e-12);
}

TEST(TopologyMetrics, LabelsAndConfusion) {
  TopologyMetrics m(3);
  m.add_label(0, 0);
  m.add_label(0, 1);
  m.add_label(1, 1);
  m.add_label(-1, 2);  // unknown truth: not counted
  const auto s = m.compute();
  EXPECT_EQ(s.panels, 3);
  EXPECT_NEAR(s.label_accuracy, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.class_accuracy[0], 0.5, 1e-12);
  EXPECT_NEAR(s.class_accuracy[1], 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(s.class_accuracy[2]));
  EXPECT_EQ(s.confusion[0][1], 1);
  EXPECT_THROW(m.add_label(3, 0), std::exception);
}

TEST(TopologyMetrics, EmptyIsZeroNotNan) {
  const auto s = TopologyMetrics(12).compute();
  EXPECT_EQ(s.label_accuracy, 0.0);
  EXPECT_EQ(s.average_precision, 0.0);
  EXPECT_FALSE(format_topology_scores(s).empty());
}

}  // namespace
}  // namespace seamnet
