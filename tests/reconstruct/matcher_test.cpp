// The learned cluster matcher: loss gradient against finite differences, training, file format and
// bad files, assignment, and the case it exists for — two mirror-symmetric stretches whose
// geometry ties and whose context (what is sewn beyond the ends) does not.
#include "seamnet/reconstruct/matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/eval/stitch_metrics.h"
#include "test_patterns.h"

namespace seamnet {
namespace {

using testing_patterns::rect;

std::vector<std::pair<MatchFeatures, bool>> synthetic_examples(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::pair<MatchFeatures, bool>> ex;
  for (int i = 0; i < n; ++i) {
    const bool match = i % 3 == 0;
    MatchFeatures f{};
    for (int k = 0; k < kNumMatchFeatures; ++k) f[k] = std::abs(noise(rng)) * (k + 1);
    f[0] = match ? 0.05 * std::abs(noise(rng)) : 0.3 + std::abs(noise(rng));  // matches agree in length
    f[7] = match ? 0.0 : 2.0 * (i % 2);
    ex.emplace_back(f, match);
  }
  return ex;
}

TEST(ClusterMatcher, LossGradientMatchesFiniteDifferences) {
  const auto ex = synthetic_examples(40, 3);
  ClusterMatcher m;
  for (int k = 0; k < kNumMatchFeatures; ++k) {
    m.mean[k] = 0.1 * k;
    m.scale[k] = 1.0 + 0.2 * k;
    m.weight[k] = 0.3 * std::sin(k + 1.0);
  }
  m.bias = -0.4;
  std::array<double, kNumMatchFeatures + 1> g{};
  matcher_loss(m, ex, 0.05, &g);
  const double h = 1e-6;
  for (int k = 0; k <= kNumMatchFeatures; ++k) {
    ClusterMatcher p = m, q = m;
    double& pk = k < kNumMatchFeatures ? p.weight[k] : p.bias;
    double& qk = k < kNumMatchFeatures ? q.weight[k] : q.bias;
    pk += h;
    qk -= h;
    const double fd = (matcher_loss(p, ex, 0.05) - matcher_loss(q, ex, 0.05)) / (2 * h);
    EXPECT_NEAR(g[k], fd, 1e-7) << "parameter " << k;
  }
}

TEST(ClusterMatcher, TrainingLearnsTheSeparatingFeaturesDeterministically) {
  const auto ex = synthetic_examples(300, 5);
  const ClusterMatcher m = train_cluster_matcher(ex);
  int right = 0;
  for (const auto& [f, y] : ex) right += (m.probability(f) > 0.5) == y;
  EXPECT_GT(right, 0.97 * ex.size());
  EXPECT_LT(m.weight[0], 0);  // longer length mismatch → less likely a match
  EXPECT_LT(matcher_loss(m, ex, 0.0), 0.1 * matcher_loss(ClusterMatcher{m.mean, m.scale, {}, 0.0}, ex, 0.0));
  const ClusterMatcher again = train_cluster_matcher(ex);
  EXPECT_EQ(again.weight, m.weight);
  EXPECT_EQ(again.bias, m.bias);
  // Cost is −log p, finite and clamped.
  for (const auto& [f, y] : ex) {
    EXPECT_NEAR(m.cost(f), std::min(30.0, -std::log(m.probability(f))), 1e-9);
    EXPECT_GE(m.cost(f), 0.0);
  }
  EXPECT_THROW(train_cluster_matcher({}), Error);
}

TEST(ClusterMatcher, FileRoundTripAndBadFiles) {
  const ClusterMatcher m = train_cluster_matcher(synthetic_examples(60, 9));
  const std::string path = ::testing::TempDir() + "seamnet_matcher.json";
  save_cluster_matcher(m, path, R"({"note":"test"})");
  const ClusterMatcher r = load_cluster_matcher(path);
  EXPECT_EQ(r.weight, m.weight);
  EXPECT_EQ(r.mean, m.mean);
  EXPECT_EQ(r.scale, m.scale);
  EXPECT_EQ(r.bias, m.bias);

  auto message = [](const std::string& text) {
    try {
      cluster_matcher_from_json(text, "bad.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = cluster_matcher_to_json(m);
  EXPECT_NE(message("{not json").find("bad.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message(R"({"format":"other"})").find("not a cluster matcher file"), std::string::npos);
  EXPECT_NE(message(R"({"format":"seamnet-cluster-matcher","version":7})").find("version 7"), std::string::npos);
  auto with = [&](const char* key, const std::string& value) {
    nlohmann::json j = nlohmann::json::parse(good);
    j[key] = nlohmann::json::parse(value);
    return j.dump();
  };
  EXPECT_NE(message(with("weight", "[1,2]")).find("\"weight\" must be an array of 8"), std::string::npos);
  EXPECT_NE(message(with("mean", "[1,2,3,4,5,6,7,\"x\"]")).find("\"mean\"[7] is not a finite number"), std::string::npos);
  EXPECT_NE(message(with("scale", "[1,1,1,0,1,1,1,1]")).find("\"scale\"[3] must be > 0"), std::string::npos);
  EXPECT_NE(message(with("bias", "null")).find("\"bias\""), std::string::npos);
  EXPECT_NE(message(with("features", "[\"a\"]")).find("\"features\""), std::string::npos);
  EXPECT_THROW(load_cluster_matcher("/nonexistent/matcher.json"), Error);
}

TEST(ClusterMatcher, AssignmentTakesTheLeastTotalCost) {
  // Greedy would take (0,0) = 1 and then (1,1) = 9; the best is (0,1) + (1,0) = 2 + 3.
  auto pick = assign_clusters({{1, 2}, {3, 9}});
  ASSERT_EQ(pick.size(), 2u);
  std::sort(pick.begin(), pick.end());
  EXPECT_EQ(pick[0], std::make_pair(size_t{0}, size_t{1}));
  EXPECT_EQ(pick[1], std::make_pair(size_t{1}, size_t{0}));
  EXPECT_EQ(assign_clusters({{5, 1, 7}}).front(), std::make_pair(size_t{0}, size_t{1}));  // 1 × 3: one match
  EXPECT_TRUE(assign_clusters({}).empty());
}

Stitch stitch(int pa, int ea, int pb, int eb) {
  Stitch s;
  s.a = {pa, ea};
  s.b = {pb, eb};
  return s;
}

// Front and back waistband (equal rectangles) sewn at both short sides, each sewn along its lower
// edge to its own skirt panel. Rect edges: 0 bottom, 1 right, 2 top, 3 left.
Pattern waistband_tube() {
  Pattern p;
  p.panels = {rect("wb_front", 0, 30, 20, 4), rect("wb_back", 25, 30, 20, 4), rect("skirt_front", 0, 0, 20, 20),
              rect("skirt_back", 25, 0, 20, 20)};
  p.stitches = {stitch(0, 1, 1, 3), stitch(0, 3, 1, 1), stitch(0, 0, 2, 2), stitch(1, 0, 3, 2)};
  return p;
}

TEST(ClusterMatcher, ContextTellsTiedSymmetricStretchesApart) {
  const Pattern p = waistband_tube();
  const auto bs = make_boundaries(p);
  const auto gt = seams_from_stitches(p, bs);
  const auto problems = match_problems(p, bs, gt, {}, 4);
  ASSERT_EQ(problems.size(), 1u);  // only the two waistbands have two clusters each
  const MatchProblem& mp = problems[0];
  ASSERT_EQ(mp.features.size(), 2u);
  ASSERT_EQ(mp.features[0].size(), 2u);
  EXPECT_NE(mp.truth[0][0], mp.truth[0][1]);
  EXPECT_EQ(mp.truth[0][0], mp.truth[1][1]);
  EXPECT_NE(mp.truth[0][0], mp.truth[1][0]);
  // Geometry (features 0–6) cannot tell the two assignments apart …
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(mp.features[0][0][k], mp.features[0][1][k], 1e-9) << match_feature_name(k);
  EXPECT_NEAR(geometric_match_cost(mp.features[0][0]) + geometric_match_cost(mp.features[1][1]),
              geometric_match_cost(mp.features[0][1]) + geometric_match_cost(mp.features[1][0]), 1e-9);
  // … what is sewn beyond the ends can: skirt-side end meets skirt-side end.
  for (size_t i = 0; i < 2; ++i)
    for (size_t j = 0; j < 2; ++j) EXPECT_DOUBLE_EQ(mp.features[i][j][7], mp.truth[i][j] ? 0.0 : 2.0);

  // A matcher that reads that feature reconstructs the garment exactly.
  ClusterMatcher m;
  m.scale.fill(1.0);
  m.weight[7] = -4.0;
  m.bias = 2.0;
  EXPECT_DOUBLE_EQ(assignment_accuracy(problems, &m), 1.0);
  ReconstructOptions o;
  o.matcher = std::make_shared<ClusterMatcher>(m);
  const auto res = reconstruct_seams(p, bs, evidence_from_seams(gt, bs, 4), o);
  const StitchScores s = score(evaluate_stitches(bs, gt, res.seams));
  EXPECT_GT(s.point_f1, 0.97);
  EXPECT_DOUBLE_EQ(s.seam_f1, 1.0);
}

}  // namespace
}  // namespace seamnet
