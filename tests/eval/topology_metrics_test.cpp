// Golden values for the Table-1 metrics, computed by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "seamnet/core/error.h"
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

// Two interchangeable panels (group 0: truth left, right sleeve) and one singleton (front bodice),
// predicted right, left, front bodice: strict LA 1/3; up to interchangeable panels {2,3} = {3,2}:
// LA~ = 1; ceiling: group 0 can have at most one right under the strict rule, so LA* = 2/3.
// Pairs: (0,1) class (g0,g0) 0 of 1 sewn; (0,2) sewn and (1,2) not, class (g0,g1) 1 of 2 → oracle
// scores 0, 0.5, 0.5: E-F1* at 0.5 = 2·(½·1)/(½+1) = 2/3; MAP* = one block of two with one
// positive → ½.
TEST(TopologyMetrics, InterchangeablePanelsAndCeilings) {
  TopologyMetrics m(12);
  const std::vector<int> truth = {2, 3, 4}, pred = {3, 2, 4}, group = {0, 0, 1};
  for (int i = 0; i < 3; ++i) m.add_label(truth[i], pred[i]);
  const std::vector<uint8_t> conn = {0, 0, 1, 0, 0, 0, 1, 0, 0};
  m.add_pair(0.9f, false);
  m.add_pair(0.8f, true);
  m.add_pair(0.1f, false);
  m.add_garment_symmetry(group, truth, pred, conn);
  const auto s = m.compute();
  EXPECT_NEAR(s.label_accuracy, 1.0 / 3, 1e-12);
  ASSERT_TRUE(s.has_symmetry);
  EXPECT_NEAR(s.label_accuracy_interchangeable, 1.0, 1e-12);
  EXPECT_NEAR(s.label_accuracy_ceiling, 2.0 / 3, 1e-12);
  EXPECT_EQ(s.interchangeable_panels, 2);
  EXPECT_NEAR(s.f1_ceiling, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.average_precision_ceiling, 0.5, 1e-12);
  // Candidates at the default 0.3: scores 0.9 (not sewn) and 0.8 (sewn) → P ½, R 1.
  EXPECT_NEAR(s.candidate_precision, 0.5, 1e-12);
  EXPECT_NEAR(s.candidate_recall, 1.0, 1e-12);
  m.set_candidate_threshold(0.85);
  EXPECT_NEAR(m.compute().candidate_recall, 0.0, 1e-12);
  EXPECT_NE(format_topology_scores(s).find("LA~"), std::string::npos);
  EXPECT_TRUE(topology_scores_json(s).contains("label_accuracy_ceiling"));
  EXPECT_THROW(m.add_garment_symmetry({0, 0}, truth, pred, conn), Error);
}

TEST(TopologyMetrics, WithoutSymmetryNoCeilingsAreReported) {
  TopologyMetrics m(12);
  m.add_label(1, 1);
  const auto s = m.compute();
  EXPECT_FALSE(s.has_symmetry);
  EXPECT_EQ(format_topology_scores(s).find("LA~"), std::string::npos);
  EXPECT_FALSE(topology_scores_json(s).contains("label_accuracy_ceiling"));
}

}  // namespace
}  // namespace seamnet
