#include "seamnet/eval/topology_metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "seamnet/core/error.h"
#include "seamnet/pattern/labels.h"

namespace seamnet {

TopologyMetrics::TopologyMetrics(int num_labels)
    : num_labels_(num_labels),
      confusion_(static_cast<size_t>(num_labels), std::vector<int64_t>(static_cast<size_t>(num_labels), 0)) {
  SEAMNET_CHECK(num_labels > 0, "TopologyMetrics: num_labels must be > 0");
}

void TopologyMetrics::add_label(int truth, int predicted) {
  if (truth < 0) return;
  SEAMNET_CHECK(truth < num_labels_ && predicted >= 0 && predicted < num_labels_,
                "TopologyMetrics: label out of range (" << truth << ", " << predicted << ")");
  ++confusion_[static_cast<size_t>(truth)][static_cast<size_t>(predicted)];
}

void TopologyMetrics::add_pair(float score, bool connected) { pairs_.emplace_back(score, connected); }

void TopologyMetrics::add_garment_symmetry(const std::vector<int>& group, const std::vector<int>& truth,
                                           const std::vector<int>& predicted,
                                           const std::vector<uint8_t>& connected) {
  const size_t n = group.size();
  SEAMNET_CHECK(truth.size() == n && predicted.size() == n && connected.size() == n * n,
                "TopologyMetrics: symmetry sizes differ (" << n << " groups, " << truth.size() << " labels, "
                                                            << predicted.size() << " predictions, "
                                                            << connected.size() << " pair flags)");
  has_symmetry_ = true;
  // Labels: per group, multiset intersection (LA~) and most frequent true label (LA*).
  std::map<int, std::vector<int>> truths, preds;
  std::map<int, int> group_size;
  for (size_t i = 0; i < n; ++i) ++group_size[group[i]];
  for (size_t i = 0; i < n; ++i) {
    if (truth[i] < 0) continue;
    truths[group[i]].push_back(truth[i]);
    preds[group[i]].push_back(predicted[i]);
    ++sym_labelled_;
    if (group_size[group[i]] > 1) ++sym_grouped_;
  }
  for (auto& [g, t] : truths) {
    std::map<int, int> ct, cp;
    for (int v : t) ++ct[v];
    for (int v : preds[g]) ++cp[v];
    int most = 0;
    for (const auto& [label, c] : ct) {
      most = std::max(most, c);
      const auto it = cp.find(label);
      if (it != cp.end()) sym_right_ += std::min(c, it->second);
    }
    ceiling_right_ += most;
  }
  // Pairs: class = unordered (group i, group j); oracle score = the class's share of sewn pairs.
  std::map<std::pair<int, int>, std::pair<int64_t, int64_t>> classes;  // (sewn, pairs)
  auto key = [&](size_t i, size_t j) { return std::make_pair(std::min(group[i], group[j]), std::max(group[i], group[j])); };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      auto& c = classes[key(i, j)];
      c.first += connected[i * n + j] ? 1 : 0;
      ++c.second;
    }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const auto& c = classes[key(i, j)];
      oracle_pairs_.emplace_back(static_cast<float>(static_cast<double>(c.first) / c.second), connected[i * n + j] != 0);
    }
}

namespace {

struct PairScores {
  double f1 = 0, precision = 0, recall = 0, threshold = 0.5, f1_at_half = 0, average_precision = 0;
  int64_t pairs = 0, positives = 0;
};

PairScores score_pairs(std::vector<std::pair<float, bool>> sorted) {
  PairScores s;
  std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  s.pairs = static_cast<int64_t>(sorted.size());
  for (const auto& p : sorted) s.positives += p.second;
  if (s.pairs == 0) return s;

  // Walk blocks of equal score from the top: after each block, predicting "score ≥ block score"
  // gives tp/fp; AP adds the block's positives at the block-end precision.
  int64_t tp = 0, fp = 0, tp_half = 0, fp_half = 0;
  double best_f1 = -1, ap = 0;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    int64_t block_pos = 0;
    while (j < sorted.size() && sorted[j].first == sorted[i].first) block_pos += sorted[j++].second;
    tp += block_pos;
    fp += static_cast<int64_t>(j - i) - block_pos;
    const double precision = static_cast<double>(tp) / (tp + fp);
    const double recall = s.positives ? static_cast<double>(tp) / s.positives : 0.0;
    const double f1 = tp ? 2 * precision * recall / (precision + recall) : 0.0;
    if (f1 > best_f1) {  // strictly better only: ties keep the larger threshold (seen first)
      best_f1 = f1;
      s.f1 = f1;
      s.precision = precision;
      s.recall = recall;
      s.threshold = sorted[i].first;
    }
    if (sorted[i].first >= 0.5f) {
      tp_half = tp;
      fp_half = fp;
    }
    ap += block_pos * precision;
    i = j;
  }
  s.average_precision = s.positives ? ap / s.positives : 0.0;
  if (tp_half > 0) {
    const double p = static_cast<double>(tp_half) / (tp_half + fp_half);
    const double r = static_cast<double>(tp_half) / s.positives;
    s.f1_at_half = 2 * p * r / (p + r);
  }
  return s;
}

}  // namespace

TopologyMetrics::Scores TopologyMetrics::compute() const {
  Scores s;
  s.confusion = confusion_;
  s.class_accuracy.assign(static_cast<size_t>(num_labels_), std::numeric_limits<double>::quiet_NaN());
  s.class_count.assign(static_cast<size_t>(num_labels_), 0);
  int64_t correct = 0;
  for (int a = 0; a < num_labels_; ++a) {
    int64_t row = 0;
    for (int b = 0; b < num_labels_; ++b) row += confusion_[a][b];
    s.class_count[a] = row;
    s.panels += row;
    correct += confusion_[a][a];
    if (row > 0) s.class_accuracy[a] = static_cast<double>(confusion_[a][a]) / row;
  }
  s.label_accuracy = s.panels ? static_cast<double>(correct) / s.panels : 0.0;

  const PairScores p = score_pairs(pairs_);
  s.pairs = p.pairs;
  s.positive_pairs = p.positives;
  s.f1 = p.f1;
  s.precision = p.precision;
  s.recall = p.recall;
  s.threshold = p.threshold;
  s.f1_at_half = p.f1_at_half;
  s.average_precision = p.average_precision;
  s.candidate_threshold = candidate_threshold_;
  int64_t cand = 0, cand_pos = 0;
  for (const auto& [score, sewn] : pairs_)
    if (score >= candidate_threshold_) {
      ++cand;
      cand_pos += sewn;
    }
  s.candidate_precision = cand ? static_cast<double>(cand_pos) / cand : 0.0;
  s.candidate_recall = s.positive_pairs ? static_cast<double>(cand_pos) / s.positive_pairs : 0.0;
  if (has_symmetry_) {
    s.has_symmetry = true;
    s.label_accuracy_interchangeable = sym_labelled_ ? static_cast<double>(sym_right_) / sym_labelled_ : 0.0;
    s.label_accuracy_ceiling = sym_labelled_ ? static_cast<double>(ceiling_right_) / sym_labelled_ : 0.0;
    s.interchangeable_panels = sym_grouped_;
    const PairScores o = score_pairs(oracle_pairs_);
    s.f1_ceiling = o.f1;
    s.average_precision_ceiling = o.average_precision;
  }
  return s;
}

std::string format_topology_scores(const TopologyMetrics::Scores& s) {
  std::ostringstream o;
  o << std::fixed;
  o << "panels " << s.panels << ", pairs " << s.pairs << " (" << s.positive_pairs << " sewn)\n";
  o << "   LA(%)    E-F1     THR     E-P     E-R     MAP   E-F1@0.5\n";
  o << std::setprecision(2) << std::setw(8) << 100 * s.label_accuracy << std::setprecision(4)
    << std::setw(8) << s.f1 << std::setw(8) << s.threshold << std::setw(8) << s.precision
    << std::setw(8) << s.recall << std::setw(8) << s.average_precision << std::setw(11)
    << s.f1_at_half << "\n";
  o << "at the candidate threshold " << std::setprecision(2) << s.candidate_threshold << ": E-P "
    << std::setprecision(4) << s.candidate_precision << ", E-R " << s.candidate_recall << "\n";
  if (s.has_symmetry) {
    o << "\ninterchangeable panels (identical inputs): " << s.interchangeable_panels << " of " << s.panels
      << " labelled panels\n"
      << "   LA~(%)  up to interchangeable panels  " << std::setprecision(2) << 100 * s.label_accuracy_interchangeable
      << "\n   LA*(%)  ceiling of LA                 " << 100 * s.label_accuracy_ceiling << std::setprecision(4)
      << "\n   E-F1*   ceiling of E-F1               " << s.f1_ceiling
      << "\n   MAP*    ceiling of MAP                " << s.average_precision_ceiling << "\n";
  }
  o << "\nper-class accuracy\n";
  const int n = static_cast<int>(s.class_accuracy.size());
  for (int a = 0; a < n; ++a) {
    o << "  " << std::left << std::setw(20) << label_name(a) << std::right << std::setw(7)
      << s.class_count[a] << "  ";
    if (s.class_count[a]) o << std::setprecision(2) << std::setw(6) << 100 * s.class_accuracy[a] << " %\n";
    else o << "     –\n";
  }
  o << "\nconfusion matrix (rows: truth, columns: predicted, order as above)\n";
  for (int a = 0; a < n; ++a) {
    o << "  " << std::setw(2) << a << " ";
    for (int b = 0; b < n; ++b) o << std::setw(6) << s.confusion[a][b];
    o << "\n";
  }
  return o.str();
}

nlohmann::json topology_scores_json(const TopologyMetrics::Scores& s) {
  nlohmann::json classes = nlohmann::json::array();
  for (size_t a = 0; a < s.class_accuracy.size(); ++a)
    classes.push_back({{"label", label_key(static_cast<int>(a))},
                       {"count", s.class_count[a]},
                       {"accuracy", s.class_count[a] ? nlohmann::json(s.class_accuracy[a]) : nlohmann::json()}});
  nlohmann::json j = {{"label_accuracy", s.label_accuracy},
          {"edge_f1", s.f1},
          {"threshold", s.threshold},
          {"edge_precision", s.precision},
          {"edge_recall", s.recall},
          {"edge_f1_at_0.5", s.f1_at_half},
          {"map", s.average_precision},
          {"panels", s.panels},
          {"pairs", s.pairs},
          {"positive_pairs", s.positive_pairs},
          {"classes", classes},
          {"confusion", s.confusion}};
  j["candidate"] = {{"threshold", s.candidate_threshold},
                    {"precision", s.candidate_precision},
                    {"recall", s.candidate_recall}};
  if (s.has_symmetry) {
    j["interchangeable_panels"] = s.interchangeable_panels;
    j["label_accuracy_interchangeable"] = s.label_accuracy_interchangeable;
    j["label_accuracy_ceiling"] = s.label_accuracy_ceiling;
    j["edge_f1_ceiling"] = s.f1_ceiling;
    j["map_ceiling"] = s.average_precision_ceiling;
  }
  return j;
}

}  // namespace seamnet
