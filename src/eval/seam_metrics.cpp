#include "seamnet/eval/seam_metrics.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "seamnet/core/error.h"

namespace seamnet {

namespace {

double dice(const std::vector<float>& prob, const std::vector<uint8_t>& truth, double t) {
  int64_t inter = 0, p = 0, g = 0;
  for (size_t i = 0; i < prob.size(); ++i) {
    const bool on = prob[i] >= t;
    p += on;
    g += truth[i] != 0;
    inter += on && truth[i];
  }
  return p + g > 0 ? 2.0 * inter / (p + g) : 1.0;
}

}  // namespace

void SeamMetrics::add_garment(const std::vector<SeamMapObservation>& pairs) {
  ++garments_;
  // Per panel: how many pairs claim each sample.
  std::map<int, std::vector<int>> claims;
  for (const SeamMapObservation& o : pairs) {
    SEAMNET_CHECK(o.pixel_prob.size() == o.pixel_truth.size() && o.sample_prob.size() == o.sample_truth.size(),
                  "SeamMetrics: pair (" << o.panel << ", " << o.partner << ") has mismatched sizes");
    const size_t s = o.sample_prob.size();
    auto& c = claims[o.panel];
    if (c.empty()) c.assign(s, 0);
    SEAMNET_CHECK(c.size() == s, "SeamMetrics: panel " << o.panel << " observed with different sample counts");
    int64_t on = 0, truth_on = 0;
    for (size_t k = 0; k < s; ++k) {
      const bool x = o.sample_prob[k] >= threshold_;
      c[k] += x;
      on += x;
      truth_on += o.sample_truth[k] != 0;
    }
    if (!o.has_truth) {
      ++false_;
      empty_ += on == 0;
      continue;
    }
    ++gt_;
    dice_sum_ += dice(o.pixel_prob, o.pixel_truth, threshold_);
    arc_sum_ += dice(o.sample_prob, o.sample_truth, threshold_);
    const double ds = s ? o.loop_length_cm / s : 0;
    const double lt = truth_on * ds, lp = on * ds;
    rle_sum_ += lt > 0 ? std::abs(lp - lt) / lt : (lp > 0 ? 1.0 : 0.0);
  }
  for (const auto& [panel, c] : claims)
    for (int n : c) {
      claimed_ += n >= 1;
      overlap_ += n >= 2;
    }
}

SeamMetrics::Scores SeamMetrics::compute() const {
  Scores s;
  s.gt_pairs = gt_;
  s.false_pairs = false_;
  s.garments = garments_;
  s.overlap_samples = overlap_;
  s.claimed_samples = claimed_;
  if (gt_) {
    s.pixel_dice = dice_sum_ / gt_;
    s.arc_dice = arc_sum_ / gt_;
    s.rle = rle_sum_ / gt_;
  }
  if (false_) s.empty_rate = static_cast<double>(empty_) / false_;
  if (claimed_) s.overlap_ratio = static_cast<double>(overlap_) / claimed_;
  return s;
}

std::string format_seam_scores(const SeamMetrics::Scores& s) {
  std::ostringstream o;
  o << std::fixed << s.garments << " garments, " << s.gt_pairs << " GT pairs, " << s.false_pairs
    << " false pairs\n  PixelDice  ArcDice      RLE  Overlap  EmptyRate\n" << std::setprecision(4)
    << std::setw(11) << s.pixel_dice << std::setw(9) << s.arc_dice << std::setw(9) << s.rle
    << std::setw(9) << s.overlap_ratio << std::setw(11) << s.empty_rate << "\n";
  return o.str();
}

nlohmann::json seam_scores_json(const SeamMetrics::Scores& s) {
  return {{"pixel_dice", s.pixel_dice}, {"arc_dice", s.arc_dice},   {"rle", s.rle},
          {"overlap_ratio", s.overlap_ratio}, {"empty_rate", s.empty_rate}, {"gt_pairs", s.gt_pairs},
          {"false_pairs", s.false_pairs},     {"garments", s.garments}};
}

}  // namespace seamnet
