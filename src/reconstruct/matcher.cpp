#include "seamnet/reconstruct/matcher.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"

namespace seamnet {

namespace {

constexpr const char* kFormat = "seamnet-cluster-matcher";
constexpr int kVersion = 1;
constexpr const char* kNames[kNumMatchFeatures] = {"log_length_ratio", "turning_inside", "turning_beyond",
                                                   "start_turn",       "end_turn",       "boundary_share",
                                                   "segment_count",    "sewn_beyond"};

double sigmoid(double x) { return x >= 0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x)); }

// log(1 + e^x) without overflow.
double softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

MatchFeatures standardised(const ClusterMatcher& m, const MatchFeatures& f) {
  MatchFeatures z;
  for (int k = 0; k < kNumMatchFeatures; ++k) z[k] = (f[k] - m.mean[k]) / m.scale[k];
  return z;
}

}  // namespace

const char* match_feature_name(int k) {
  SEAMNET_CHECK(k >= 0 && k < kNumMatchFeatures, "no match feature " << k);
  return kNames[k];
}

double geometric_match_cost(const MatchFeatures& f) { return f[0] + f[1] + f[2] + f[3] + f[4]; }

double ClusterMatcher::logit(const MatchFeatures& f) const {
  const MatchFeatures z = standardised(*this, f);
  double s = bias;
  for (int k = 0; k < kNumMatchFeatures; ++k) s += weight[k] * z[k];
  return s;
}

double ClusterMatcher::probability(const MatchFeatures& f) const { return sigmoid(logit(f)); }

double ClusterMatcher::cost(const MatchFeatures& f) const { return std::clamp(softplus(-logit(f)), 0.0, 30.0); }

std::string cluster_matcher_to_json(const ClusterMatcher& m, const std::string& provenance_json) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["features"] = std::vector<std::string>(std::begin(kNames), std::end(kNames));
  j["mean"] = m.mean;
  j["scale"] = m.scale;
  j["weight"] = m.weight;
  j["bias"] = m.bias;
  j["provenance"] = nlohmann::json::parse(provenance_json);
  return j.dump(2) + "\n";
}

ClusterMatcher cluster_matcher_from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat)
    throw Error(source + ": not a cluster matcher file (\"format\" must be \"" + kFormat + "\")");
  if (j.value("version", 0) != kVersion)
    throw Error(source + ": cluster matcher version " + j.value("version", nlohmann::json(0)).dump() + " not supported");
  ClusterMatcher m;
  auto read = [&](const char* key, MatchFeatures& out) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != kNumMatchFeatures)
      throw Error(source + ": field \"" + key + "\" must be an array of " + std::to_string(kNumMatchFeatures) + " numbers");
    for (int k = 0; k < kNumMatchFeatures; ++k) {
      const auto& v = j[key][k];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw Error(source + ": field \"" + key + "\"[" + std::to_string(k) + "] is not a finite number");
      out[k] = v.get<double>();
    }
  };
  read("mean", m.mean);
  read("scale", m.scale);
  read("weight", m.weight);
  for (int k = 0; k < kNumMatchFeatures; ++k)
    if (!(m.scale[k] > 0)) throw Error(source + ": field \"scale\"[" + std::to_string(k) + "] must be > 0");
  if (!j.contains("bias") || !j["bias"].is_number() || !std::isfinite(j["bias"].get<double>()))
    throw Error(source + ": field \"bias\" must be a finite number");
  m.bias = j["bias"].get<double>();
  if (j.contains("features")) {
    const auto& names = j["features"];
    for (int k = 0; k < kNumMatchFeatures; ++k)
      if (!names.is_array() || names.size() != kNumMatchFeatures || names[k] != kNames[k])
        throw Error(source + ": field \"features\" does not list this version's features");
  }
  return m;
}

ClusterMatcher load_cluster_matcher(const std::string& path) {
  return cluster_matcher_from_json(read_text_file(path, size_t{1} << 20), path);
}

void save_cluster_matcher(const ClusterMatcher& m, const std::string& path, const std::string& provenance_json) {
  write_file_atomic(path, cluster_matcher_to_json(m, provenance_json));
}

double matcher_loss(const ClusterMatcher& m, const std::vector<std::pair<MatchFeatures, bool>>& ex, double l2,
                    std::array<double, kNumMatchFeatures + 1>* grad) {
  if (grad) grad->fill(0.0);
  double loss = 0;
  const double inv = ex.empty() ? 0.0 : 1.0 / static_cast<double>(ex.size());
  for (const auto& [f, y] : ex) {
    const double s = m.logit(f);
    loss += (y ? softplus(-s) : softplus(s)) * inv;
    if (grad) {
      const double d = (sigmoid(s) - (y ? 1.0 : 0.0)) * inv;
      const MatchFeatures z = standardised(m, f);
      for (int k = 0; k < kNumMatchFeatures; ++k) (*grad)[k] += d * z[k];
      (*grad)[kNumMatchFeatures] += d;
    }
  }
  for (int k = 0; k < kNumMatchFeatures; ++k) {
    loss += 0.5 * l2 * m.weight[k] * m.weight[k];
    if (grad) (*grad)[k] += l2 * m.weight[k];
  }
  return loss;
}

ClusterMatcher train_cluster_matcher(const std::vector<std::pair<MatchFeatures, bool>>& ex,
                                     const MatcherTrainOptions& o) {
  SEAMNET_CHECK(!ex.empty(), "no examples to train the cluster matcher on");
  ClusterMatcher m;
  const double n = static_cast<double>(ex.size());
  for (const auto& e : ex)
    for (int k = 0; k < kNumMatchFeatures; ++k) m.mean[k] += e.first[k] / n;
  for (const auto& e : ex)
    for (int k = 0; k < kNumMatchFeatures; ++k) m.scale[k] += (e.first[k] - m.mean[k]) * (e.first[k] - m.mean[k]) / n;
  for (int k = 0; k < kNumMatchFeatures; ++k) m.scale[k] = std::max(std::sqrt(m.scale[k]), 1e-6);

  constexpr int P = kNumMatchFeatures + 1;
  Eigen::MatrixXd Z(static_cast<Eigen::Index>(ex.size()), P);
  Eigen::VectorXd y(static_cast<Eigen::Index>(ex.size()));
  for (size_t i = 0; i < ex.size(); ++i) {
    const MatchFeatures z = standardised(m, ex[i].first);
    for (int k = 0; k < kNumMatchFeatures; ++k) Z(i, k) = z[k];
    Z(i, kNumMatchFeatures) = 1.0;
    y(i) = ex[i].second ? 1.0 : 0.0;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(P);
  Eigen::VectorXd reg = Eigen::VectorXd::Constant(P, o.l2);
  reg(kNumMatchFeatures) = 0;
  double prev = 1e300;
  for (int it = 0; it < o.iterations; ++it) {
    Eigen::VectorXd s = Z * w;
    Eigen::VectorXd p = s.unaryExpr([](double v) { return sigmoid(v); });
    Eigen::VectorXd g = Z.transpose() * (p - y) / n + reg.cwiseProduct(w);
    Eigen::VectorXd h = (p.array() * (1.0 - p.array())).matrix() / n;
    Eigen::MatrixXd H = Z.transpose() * h.asDiagonal() * Z;
    H.diagonal() += reg + Eigen::VectorXd::Constant(P, 1e-9);
    Eigen::VectorXd step = H.ldlt().solve(g);
    // Damped Newton: halve the step until the loss does not rise (separable data diverge otherwise).
    auto loss_at = [&](const Eigen::VectorXd& v) {
      Eigen::VectorXd sv = Z * v;
      double l = 0;
      for (Eigen::Index i = 0; i < sv.size(); ++i) l += (y(i) > 0.5 ? softplus(-sv(i)) : softplus(sv(i))) / n;
      return l + 0.5 * (reg.cwiseProduct(v)).dot(v);
    };
    double t = 1.0, cur = loss_at(w), next = cur;
    Eigen::VectorXd cand = w;
    for (int h2 = 0; h2 < 30; ++h2, t *= 0.5) {
      cand = w - t * step;
      next = loss_at(cand);
      if (next <= cur) break;
    }
    if (next > cur) break;
    w = cand;
    if (std::abs(prev - next) < 1e-12) break;
    prev = next;
  }
  for (int k = 0; k < kNumMatchFeatures; ++k) m.weight[k] = w(k);
  m.bias = w(kNumMatchFeatures);
  return m;
}

namespace {

// Share of problems whose least-cost assignment under `cost` holds as many true matches as it can.
template <class Cost>
double accuracy_under(const std::vector<MatchProblem>& problems, const Cost& cost_of) {
  if (problems.empty()) return 1.0;
  int right = 0;
  for (const MatchProblem& mp : problems) {
    std::vector<std::vector<double>> cost(mp.features.size());
    size_t truths = 0;
    for (size_t i = 0; i < mp.features.size(); ++i)
      for (size_t j = 0; j < mp.features[i].size(); ++j) {
        cost[i].push_back(cost_of(mp.features[i][j], mp.truth[i][j]));
        truths += mp.truth[i][j];
      }
    const auto pick = assign_clusters(cost);
    size_t good = 0;
    for (auto [i, j] : pick) good += mp.truth[i][j];
    right += good == std::min(truths, pick.size());
  }
  return static_cast<double>(right) / static_cast<double>(problems.size());
}

}  // namespace

double assignment_accuracy(const std::vector<MatchProblem>& problems, const ClusterMatcher* matcher) {
  return accuracy_under(problems, [matcher](const MatchFeatures& f, bool) {
    return matcher ? matcher->cost(f) : geometric_match_cost(f);
  });
}

double assignment_accuracy_ceiling(const std::vector<MatchProblem>& problems) {
  return accuracy_under(problems, [](const MatchFeatures&, bool truth) { return truth ? 0.0 : 1.0; });
}

}  // namespace seamnet
