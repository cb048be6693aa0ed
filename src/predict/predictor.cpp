#include "seamnet/predict/predictor.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/pattern/labels.h"
#include "seamnet/reconstruct/matcher.h"
#include "seamnet/reconstruct/sides.h"
#include "seamnet/reconstruct/stitch_writer.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

using nlohmann::json;

raster::GarmentInputOptions input_options_from_json(const std::string& text) {
  raster::GarmentInputOptions o;
  o.targets = false;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("model metadata: not valid JSON: ") + e.what());
  }
  const json& r = j.contains("raster") && j["raster"].contains("raster") ? j["raster"] : j;
  SEAMNET_CHECK(r.contains("raster"), "model metadata: no raster options (was the model trained by seamnet train?)");
  try {
    const json& ras = r["raster"];
    o.raster.res_px = ras.value("res_px", o.raster.res_px);
    o.raster.fill = ras.value("fill", o.raster.fill);
    o.raster.samples = ras.value("samples", o.raster.samples);
    o.raster.flatten_tol_px = ras.value("flatten_tol_px", o.raster.flatten_tol_px);
    if (r.contains("canon")) {
      const json& c = r["canon"];
      o.canon.corner_deg = c.value("corner_deg", o.canon.corner_deg);
      o.canon.merge_tol_cm = c.value("merge_tol_cm", o.canon.merge_tol_cm);
      o.canon.control_grid_cm = c.value("control_grid_cm", o.canon.control_grid_cm);
      o.canon.resample_spacing_cm = c.value("resample_spacing_cm", o.canon.resample_spacing_cm);
    }
    if (r.contains("similarity")) {
      const json& s = r["similarity"];
      o.similarity.tau_l_cm = s.value("tau_l_cm", o.similarity.tau_l_cm);
      o.similarity.w_length = s.value("w_length", o.similarity.w_length);
      o.similarity.w_straightness = s.value("w_straightness", o.similarity.w_straightness);
      o.similarity.w_turning = s.value("w_turning", o.similarity.w_turning);
    }
  } catch (const json::exception& e) {
    throw Error(std::string("model metadata: bad raster options: ") + e.what());
  }
  return o;
}

namespace {

bool same_raster(const raster::GarmentInputOptions& a, const raster::GarmentInputOptions& b) {
  return a.raster.res_px == b.raster.res_px && a.raster.fill == b.raster.fill && a.raster.samples == b.raster.samples &&
         a.raster.flatten_tol_px == b.raster.flatten_tol_px && a.canon.corner_deg == b.canon.corner_deg &&
         a.canon.resample_spacing_cm == b.canon.resample_spacing_cm;
}

// Images [N, C, R, R] of the given channels, descriptors [N, 5].
std::pair<torch::Tensor, torch::Tensor> panel_tensors(const raster::GarmentInput& in, const int* channels, int count,
                                                      const raster::RasterOptions& ro) {
  const int64_t n = in.panel_count(), r = ro.res_px, plane = r * r;
  torch::Tensor images = torch::empty({n, count, r, r});
  torch::Tensor desc = torch::empty({n, raster::kNumDescriptors});
  for (int64_t i = 0; i < n; ++i) {
    const auto& pr = in.panels[i].raster;
    for (int c = 0; c < count; ++c)
      std::copy_n(pr.channels.data() + channels[c] * plane, plane, images.data_ptr<float>() + (i * count + c) * plane);
    const auto d = raster::normalised_descriptors(pr.descriptors, ro);
    std::copy(d.begin(), d.end(), desc.data_ptr<float>() + i * raster::kNumDescriptors);
  }
  return {images, desc};
}

// The map of one ordered pair read at panel a's samples, sorted by stored-loop position.
BoundaryEvidence read_evidence(const raster::PanelRaster& r, const float* map) {
  std::vector<size_t> order(r.samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t x, size_t y) { return r.samples[x].stored_cm < r.samples[y].stored_cm; });
  BoundaryEvidence e;
  for (size_t k : order) {
    e.position_cm.push_back(r.samples[k].stored_cm);
    e.prob.push_back(map[r.samples[k].pixel]);
  }
  return e;
}

// `e` with each probability averaged with `other`'s reading at the same stored-loop position
// (linear between other's samples, around the loop of length `loop_cm`).
void average_with(BoundaryEvidence& e, const BoundaryEvidence& other, double loop_cm) {
  const size_t m = other.position_cm.size();
  if (m == 0) return;
  for (size_t k = 0; k < e.prob.size(); ++k) {
    const double s = e.position_cm[k];
    const size_t hi = static_cast<size_t>(std::upper_bound(other.position_cm.begin(), other.position_cm.end(), s) -
                                          other.position_cm.begin());
    const size_t i1 = hi % m, i0 = (hi + m - 1) % m;
    double s0 = other.position_cm[i0], s1 = other.position_cm[i1];
    if (hi == 0) s0 -= loop_cm;
    if (hi == m) s1 += loop_cm;
    const double w = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
    const double v = (1 - w) * other.prob[i0] + w * other.prob[i1];
    e.prob[k] = static_cast<float>(0.5 * (e.prob[k] + v));
  }
}

// Label probabilities with left and right exchanged (sleeves, pants): the reading of a mirror image.
torch::Tensor swap_left_right(const torch::Tensor& probs) {
  std::vector<int64_t> perm(static_cast<size_t>(probs.size(1)));
  std::iota(perm.begin(), perm.end(), 0);
  auto swap = [&](PanelLabel a, PanelLabel b) { std::swap(perm[static_cast<size_t>(a)], perm[static_cast<size_t>(b)]); };
  swap(PanelLabel::kLeftSleeve, PanelLabel::kRightSleeve);
  swap(PanelLabel::kLeftFrontPants, PanelLabel::kRightFrontPants);
  swap(PanelLabel::kLeftBackPants, PanelLabel::kRightBackPants);
  return probs.index_select(1, torch::tensor(perm, torch::kInt64));
}

// Mean probability over the samples at or above ½ (0 when there are none).
double mean_on_probability(const std::vector<float>& prob) {
  double sum = 0;
  int n = 0;
  for (float p : prob)
    if (p >= 0.5f) {
      sum += p;
      ++n;
    }
  return n ? sum / n : 0.0;
}

// Per panel, the perimeter (cm) and area (cm²) of its raster descriptors.
std::pair<std::vector<double>, std::vector<double>> perimeters_and_areas(const raster::GarmentInput& in) {
  std::vector<double> perimeter, area;
  for (const auto& panel : in.panels) {
    perimeter.push_back(panel.raster.descriptors.perimeter_cm);
    area.push_back(panel.raster.descriptors.area_cm2);
  }
  return {perimeter, area};
}

bool is_bodice(int label) {
  return label == static_cast<int>(PanelLabel::kFrontBodice) || label == static_cast<int>(PanelLabel::kBackBodice);
}

}  // namespace

namespace {

// keep_strongest_per_sample on the pairs of `evidence` that `take` accepts (the others neither
// compete nor change).
template <typename Take>
void strongest_per_sample(std::vector<PairEvidence>& evidence, int panel_count, double pair_exponent, Take take) {
  // Every reading of panel p's boundary: all were read at p's samples in the same order.
  std::vector<std::vector<std::vector<float>*>> readings(static_cast<size_t>(panel_count));
  std::vector<std::vector<double>> weight(static_cast<size_t>(panel_count));
  for (size_t k = 0; k < evidence.size(); ++k) {
    if (!take(k)) continue;
    PairEvidence& e = evidence[k];
    const double w = pair_exponent > 0 ? std::pow(std::max(e.pair_probability, 1e-9), pair_exponent) : 1.0;
    readings.at(static_cast<size_t>(e.panel_a)).push_back(&e.a.prob);
    weight.at(static_cast<size_t>(e.panel_a)).push_back(w);
    if (e.panel_b != e.panel_a) {
      readings.at(static_cast<size_t>(e.panel_b)).push_back(&e.b.prob);
      weight.at(static_cast<size_t>(e.panel_b)).push_back(w);
    }
  }
  for (size_t p = 0; p < readings.size(); ++p) {
    const auto& maps = readings[p];
    const auto& w = weight[p];
    if (maps.size() < 2) continue;
    const size_t s = maps.front()->size();
    for (const auto* m : maps) SEAMNET_CHECK(m->size() == s, "evidence of one panel read at different samples");
    for (size_t k = 0; k < s; ++k) {
      size_t best = 0;
      for (size_t m = 1; m < maps.size(); ++m)
        if ((*maps[m])[k] * w[m] > (*maps[best])[k] * w[best]) best = m;
      for (size_t m = 0; m < maps.size(); ++m)
        if (m != best) (*maps[m])[k] = 0.0f;
    }
  }
}

}  // namespace

void keep_strongest_per_sample(std::vector<PairEvidence>& evidence, int panel_count, double pair_exponent) {
  strongest_per_sample(evidence, panel_count, pair_exponent, [](size_t) { return true; });
}

int keep_consistent_per_sample(std::vector<PairEvidence>& evidence, int panel_count, double threshold,
                               double keep_fraction, int max_rounds) {
  const size_t m = evidence.size();
  auto sides = [&](size_t k) { return evidence[k].panel_a == evidence[k].panel_b ? 1 : 2; };
  auto panel_of = [&](size_t k, int side) { return side == 0 ? evidence[k].panel_a : evidence[k].panel_b; };
  auto reading = [&](size_t k, int side) -> std::vector<float>& { return side == 0 ? evidence[k].a.prob : evidence[k].b.prob; };
  std::vector<std::array<std::vector<float>, 2>> original(m);
  std::vector<std::array<size_t, 2>> claimed(m, {0, 0});  // on-samples of the original readings
  for (size_t k = 0; k < m; ++k)
    for (int side = 0; side < sides(k); ++side) {
      original[k][static_cast<size_t>(side)] = reading(k, side);
      for (float v : reading(k, side)) claimed[k][static_cast<size_t>(side)] += v >= threshold;
    }
  std::vector<std::vector<bool>> locked(static_cast<size_t>(panel_count));
  for (size_t k = 0; k < m; ++k)
    for (int side = 0; side < sides(k); ++side) {
      auto& l = locked.at(static_cast<size_t>(panel_of(k, side)));
      if (l.empty()) l.assign(reading(k, side).size(), false);
      SEAMNET_CHECK(l.size() == reading(k, side).size(), "evidence of one panel read at different samples");
    }
  std::vector<bool> committed(m, false), active(m, true);
  int rounds = 0;
  for (; rounds < std::max(1, max_rounds); ++rounds) {
    // The pairs still open compete, on the samples no committed pair holds, with their original
    // readings; a pair that has lost most of one side's claim to committed pairs competes no more.
    // (A pair that dropped out was zeroed then and stays so.)
    auto open = [&](size_t k) { return !committed[k] && active[k]; };
    for (size_t k = 0; k < m; ++k) {
      if (!open(k)) continue;
      for (int side = 0; side < sides(k); ++side) {
        const auto& l = locked[static_cast<size_t>(panel_of(k, side))];
        std::vector<float>& r = reading(k, side);
        r = original[k][static_cast<size_t>(side)];
        size_t free_on = 0;
        for (size_t i = 0; i < r.size(); ++i) {
          if (l[i]) r[i] = 0.0f;
          free_on += r[i] >= threshold;
        }
        const size_t c = claimed[k][static_cast<size_t>(side)];
        if (c > 0 && static_cast<double>(free_on) < keep_fraction * static_cast<double>(c)) active[k] = false;
      }
      if (!active[k])
        for (int side = 0; side < sides(k); ++side) std::fill(reading(k, side).begin(), reading(k, side).end(), 0.0f);
    }
    strongest_per_sample(evidence, panel_count, 0.0, open);
    // Commit the pairs that kept at least keep_fraction of the claim on every side.
    bool any = false;
    for (size_t k = 0; k < m; ++k) {
      if (!open(k)) continue;
      bool consistent = true;
      for (int side = 0; side < sides(k); ++side) {
        const size_t c = claimed[k][static_cast<size_t>(side)];
        size_t kept = 0;
        for (float v : reading(k, side)) kept += v >= threshold;
        consistent = consistent && c > 0 && static_cast<double>(kept) >= keep_fraction * static_cast<double>(c);
      }
      if (!consistent) continue;
      committed[k] = any = true;
      for (int side = 0; side < sides(k); ++side) {
        auto& l = locked[static_cast<size_t>(panel_of(k, side))];
        const std::vector<float>& r = reading(k, side);
        for (size_t i = 0; i < r.size(); ++i)
          if (r[i] >= threshold) l[i] = true;
      }
    }
    if (!any) break;
  }
  return rounds;
}

std::vector<SampleRun> runs_above(const std::vector<float>& prob, double threshold, double spacing_cm,
                                  double min_run_cm) {
  std::vector<SampleRun> runs;
  const size_t S = prob.size();
  size_t start = 0;
  while (start < S && prob[start] >= threshold) ++start;  // begin at an off sample
  if (start == S) return runs;                             // none, or no end to any
  for (size_t i = 1; i <= S; ++i) {
    const size_t j = (start + i) % S;
    if (prob[j] < threshold) continue;
    size_t len = 0;
    while (len < S && prob[(j + len) % S] >= threshold) ++len;
    if (static_cast<double>(len) * spacing_cm >= min_run_cm) runs.push_back({j, len});
    i += len;
  }
  return runs;
}

int ring_interchangeable(std::vector<PairEvidence>& evidence, const std::vector<int>& group,
                         const std::vector<Boundary>& boundaries, const std::vector<std::vector<double>>& connectivity,
                         double threshold, double min_run_cm, int min_members,
                         std::vector<InterchangeableRing>* rings_out) {
  const int n = static_cast<int>(group.size());
  SEAMNET_CHECK(boundaries.size() == group.size() && connectivity.size() == group.size(),
                "ring_interchangeable: per-panel inputs of different sizes");
  int rings = 0;
  std::vector<int> ids(group.begin(), group.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (int id : ids) {
    std::vector<int> members;
    for (int p = 0; p < n; ++p)
      if (group[static_cast<size_t>(p)] == id) members.push_back(p);
    if (static_cast<int>(members.size()) < min_members) continue;
    // Per member: the strongest and the combined (1 − Π(1 − m)) reading over its partners in the group.
    std::vector<size_t> inner;
    std::vector<std::vector<float>> peak(members.size()), any(members.size());
    std::vector<const std::vector<double>*> positions(members.size(), nullptr);
    auto slot = [&](int p) { return static_cast<size_t>(std::find(members.begin(), members.end(), p) - members.begin()); };
    for (size_t k = 0; k < evidence.size(); ++k) {
      const PairEvidence& e = evidence[k];
      if (e.panel_a == e.panel_b || group[static_cast<size_t>(e.panel_a)] != id || group[static_cast<size_t>(e.panel_b)] != id)
        continue;
      inner.push_back(k);
      for (const auto* side : {&e.a, &e.b}) {
        const size_t m = slot(side == &e.a ? e.panel_a : e.panel_b);
        if (peak[m].empty()) {
          peak[m].assign(side->prob.size(), 0.0f);
          any[m].assign(side->prob.size(), 1.0f);  // Π(1 − m) first
          positions[m] = &side->position_cm;
        }
        SEAMNET_CHECK(peak[m].size() == side->prob.size(), "evidence of one panel read at different samples");
        for (size_t i = 0; i < side->prob.size(); ++i) {
          peak[m][i] = std::max(peak[m][i], side->prob[i]);
          any[m][i] *= 1.0f - side->prob[i];
        }
      }
    }
    if (inner.empty()) continue;
    // Every member must show exactly two sewn runs (its two sides), ordered along the axis that
    // separates them most: the first and the second side.
    using Run = SampleRun;
    std::vector<std::array<Run, 2>> sides(members.size());
    bool ok = true;
    Vec2 axis(0, 0);
    for (size_t m = 0; m < members.size() && ok; ++m) {
      if (peak[m].empty()) {
        ok = false;
        break;
      }
      const size_t S = peak[m].size();
      const double spacing = boundaries[static_cast<size_t>(members[m])].length() / static_cast<double>(S);
      std::vector<Run> runs = runs_above(peak[m], threshold, spacing, min_run_cm);
      if (runs.size() != 2) {
        ok = false;
        break;
      }
      auto mid = [&](const Run& r) {
        const auto& pos = *positions[m];
        return boundaries[static_cast<size_t>(members[m])].point_at(pos[(r.first + r.count / 2) % S]);
      };
      const Vec2 d = mid(runs[1]) - mid(runs[0]);
      if (m == 0) axis = std::abs(d.x()) >= std::abs(d.y()) ? Vec2(1, 0) : Vec2(0, 1);
      if (d.dot(axis) < 0) std::swap(runs[0], runs[1]);
      sides[m] = {runs[0], runs[1]};
    }
    if (!ok) continue;
    // The ring, in panel order (any order of identical panels is as right as any other): member i's
    // second side to member i + 1's first side.
    double miss = 1;
    for (size_t k : inner) miss *= 1 - evidence[k].pair_probability;
    const double probability = 1 - std::pow(miss, 2.0 / static_cast<double>(members.size()));
    std::vector<PairEvidence> ring;
    for (size_t i = 0; i < members.size(); ++i) {
      const size_t u = i, v = (i + 1) % members.size();
      PairEvidence e;
      auto reading = [&](size_t m, const Run& r) {
        BoundaryEvidence b;
        b.position_cm = *positions[m];
        b.prob.assign(peak[m].size(), 0.0f);
        for (size_t t = 0; t < r.count; ++t) {
          const size_t j = (r.first + t) % peak[m].size();
          b.prob[j] = 1.0f - any[m][j];
        }
        return b;
      };
      BoundaryEvidence bu = reading(u, sides[u][1]), bv = reading(v, sides[v][0]);
      const int pu = members[u], pv = members[v];
      e.panel_a = std::min(pu, pv);
      e.panel_b = std::max(pu, pv);
      e.a = pu < pv ? std::move(bu) : std::move(bv);
      e.b = pu < pv ? std::move(bv) : std::move(bu);
      e.pair_probability = std::max(probability, connectivity[static_cast<size_t>(pu)][static_cast<size_t>(pv)]);
      ring.push_back(std::move(e));
    }
    std::vector<PairEvidence> kept;
    for (size_t k = 0; k < evidence.size(); ++k)
      if (std::find(inner.begin(), inner.end(), k) == inner.end()) kept.push_back(std::move(evidence[k]));
    for (auto& e : ring) kept.push_back(std::move(e));
    evidence = std::move(kept);
    if (rings_out) rings_out->push_back({members, sides});
    ++rings;
  }
  return rings;
}

namespace {

// Stored-loop distance from sample `first` forward to sample i (cm).
double along_run(const std::vector<double>& pos, size_t first, size_t i, double loop_cm) {
  double d = pos[i] - pos[first];
  return d < 0 ? d + loop_cm : d;
}

SampleRun longest(const std::vector<SampleRun>& runs) {
  SampleRun best;
  for (const SampleRun& r : runs)
    if (r.count > best.count) best = r;
  return best;
}

// Grows a run of `prob` ≥ threshold to the corners (stored-loop positions, sorted) just outside its
// ends, each end by at most max_grow times the run's length (an end within inside_cm past a corner
// stays): the seam net lights a waistband's
// edge only partly where it cannot tell which gore takes which part. The new samples get the run's
// mean value.
SampleRun grow_to_corners(const SampleRun& run, std::vector<float>& prob, const std::vector<double>& pos,
                          double loop_cm, const std::vector<double>& corners, double max_grow, double inside_cm) {
  const size_t S = prob.size();
  if (corners.empty() || run.count == 0 || run.count >= S) return run;
  const size_t last = (run.first + run.count - 1) % S;
  const double from = pos[run.first], to = pos[last];
  const double length = along_run(pos, run.first, last, loop_cm);
  // To the nearest corner before the start and after the end; an end up to `inside_cm` past a
  // corner is at that corner already (the map's ends are blurred).
  double back = loop_cm, ahead = loop_cm;
  for (double c : corners) {
    back = std::min(back, std::fmod(from - c + inside_cm + 2 * loop_cm, loop_cm) - inside_cm);
    ahead = std::min(ahead, std::fmod(c - to + inside_cm + 2 * loop_cm, loop_cm) - inside_cm);
  }
  double mean = 0;
  for (size_t t = 0; t < run.count; ++t) mean += prob[(run.first + t) % S];
  mean /= static_cast<double>(run.count);
  SampleRun out = run;
  const double limit = max_grow * length;
  if (back > 0 && back <= limit)
    while (out.count < S) {
      const size_t i = (out.first + S - 1) % S;
      if (std::fmod(from - pos[i] + 2 * loop_cm, loop_cm) > back + 1e-9) break;
      prob[i] = std::max(prob[i], static_cast<float>(mean));
      out.first = i;
      ++out.count;
    }
  if (ahead > 0 && ahead <= limit)
    while (out.count < S) {
      const size_t i = (out.first + out.count) % S;
      if (std::fmod(pos[i] - to + 2 * loop_cm, loop_cm) > ahead + 1e-9) break;
      prob[i] = std::max(prob[i], static_cast<float>(mean));
      ++out.count;
    }
  return out;
}

// Samples shared by two cyclic runs of S samples.
size_t run_overlap(const SampleRun& x, const SampleRun& y, size_t S) {
  size_t n = 0;
  for (size_t t = 0; t < x.count; ++t) {
    const size_t i = (x.first + t) % S;
    if ((i + S - y.first) % S < y.count) ++n;
  }
  return n;
}

}  // namespace

int share_ring_partners(std::vector<PairEvidence>& evidence, const std::vector<InterchangeableRing>& rings,
                        const std::vector<Boundary>& boundaries, const std::vector<std::vector<double>>& connectivity,
                        const std::vector<std::vector<double>>& corners, double threshold, double min_run_cm,
                        double max_length_ratio, double link_cm, bool step_over_darts) {
  static const std::vector<double> kNone;
  auto corners_of = [&](int panel) -> const std::vector<double>& {
    return static_cast<size_t>(panel) < corners.size() ? corners[static_cast<size_t>(panel)] : kNone;
  };
  constexpr double kMaxGrow = 1.0, kCornerCm = 1.5;

  int shared = 0;
  for (const InterchangeableRing& ring : rings) {
    const size_t N = ring.members.size();
    if (N < 2 || ring.sides.size() != N) continue;
    std::map<int, size_t> slot;
    for (size_t t = 0; t < N; ++t) slot[ring.members[t]] = t;
    // The members' sample layout (identical panels: one layout), and the pairs with outside panels.
    std::vector<const std::vector<double>*> member_pos(N, nullptr);
    std::map<int, std::vector<std::pair<size_t, size_t>>> by_partner;  // partner → (member slot, evidence index)
    for (size_t k = 0; k < evidence.size(); ++k) {
      const PairEvidence& e = evidence[k];
      const bool in_a = slot.count(e.panel_a) > 0, in_b = slot.count(e.panel_b) > 0;
      if (in_a) member_pos[slot[e.panel_a]] = &e.a.position_cm;
      if (in_b && e.panel_a != e.panel_b) member_pos[slot[e.panel_b]] = &e.b.position_cm;
      if (e.panel_a == e.panel_b || in_a == in_b) continue;
      by_partner[in_a ? e.panel_b : e.panel_a].push_back({slot[in_a ? e.panel_a : e.panel_b], k});
    }
    if (std::find(member_pos.begin(), member_pos.end(), nullptr) != member_pos.end()) continue;
    const size_t S = member_pos[0]->size();
    bool same_layout = S > 0;
    for (const auto* p : member_pos) same_layout &= p->size() == S;
    if (!same_layout) continue;
    const double member_cm = boundaries[static_cast<size_t>(ring.members[0])].length();
    const double member_spacing = member_cm / static_cast<double>(S);

    struct Partner {
      int panel = -1;
      std::vector<float> peak, member_peak;  // strongest reading over the members: partner side, member side
      const std::vector<double>* pos = nullptr;
      SampleRun run, member_run;
      std::vector<char> lit;  // per sample of `run`: sewn (0: a dart's stretch the run steps over)
      double length_cm = 0, any = 0;
    };
    // Per panel, its strongest self-pair reading (darts), for stepping over darts in a partner's run.
    auto self_reading = [&](int panel) {
      std::vector<float> out;
      for (const PairEvidence& e : evidence) {
        if (e.panel_a != panel || e.panel_b != panel) continue;  // a self pair reads one side: a
        if (out.empty()) out.assign(e.a.prob.size(), 0.0f);
        if (out.size() != e.a.prob.size()) continue;
        for (size_t i = 0; i < out.size(); ++i) out[i] = std::max(out[i], e.a.prob[i]);
      }
      return out;
    };
    std::vector<Partner> partners;
    auto mid_of = [S](const SampleRun& r) { return (r.first + r.count / 2) % S; };
    auto inside = [S](const SampleRun& r, size_t i) { return (i + S - r.first) % S < r.count; };
    for (const auto& [panel, pairs] : by_partner) {
      if (pairs.size() < 2) continue;
      Partner q;
      q.panel = panel;
      q.member_peak.assign(S, 0.0f);
      bool ok = true;
      for (const auto& [t, k] : pairs) {
        const PairEvidence& e = evidence[k];
        const bool partner_is_a = e.panel_a == panel;
        const BoundaryEvidence& side = partner_is_a ? e.a : e.b;
        const BoundaryEvidence& member = partner_is_a ? e.b : e.a;
        if (q.peak.empty()) {
          q.peak.assign(side.prob.size(), 0.0f);
          q.pos = &side.position_cm;
        }
        if (side.prob.size() != q.peak.size() || member.prob.size() != S) {
          ok = false;
          break;
        }
        for (size_t i = 0; i < side.prob.size(); ++i) q.peak[i] = std::max(q.peak[i], side.prob[i]);
        for (size_t i = 0; i < S; ++i) q.member_peak[i] = std::max(q.member_peak[i], member.prob[i]);
      }
      if (!ok || q.peak.empty()) continue;
      const double partner_cm = boundaries[static_cast<size_t>(panel)].length();
      const double spacing = partner_cm / static_cast<double>(q.peak.size());
      const std::vector<SampleRun> runs = runs_above(q.peak, threshold, spacing, min_run_cm);
      q.run = longest(runs);
      q.member_run = longest(runs_above(q.member_peak, threshold, member_spacing, min_run_cm));
      if (q.run.count == 0 || q.member_run.count == 0) continue;
      const size_t P = q.peak.size();
      std::vector<char> lit(P, 0);
      auto mark = [&](const SampleRun& r) {
        for (size_t c = 0; c < r.count; ++c) lit[(r.first + c) % P] = 1;
      };
      mark(q.run);
      if (step_over_darts && runs.size() > 1) {
        // The partner's waist may be cut by darts (a bodice's bottom): runs whose gaps the
        // partner's own self-pair map lights (most of the gap) join the longest, in loop order.
        const std::vector<float> self = self_reading(panel);
        auto dart_gap = [&](size_t from, size_t count) {
          if (self.size() != P || count == 0 || static_cast<double>(count) * spacing > 0.4 * partner_cm) return false;
          size_t on = 0;
          for (size_t c = 0; c < count; ++c) on += self[(from + c) % P] >= threshold;
          return on >= 0.6 * static_cast<double>(count);
        };
        bool grew = true;
        while (grew) {
          grew = false;
          for (const SampleRun& r : runs) {
            if ((r.first + P - q.run.first) % P < q.run.count || q.run.count + r.count >= P) continue;
            const size_t end = (q.run.first + q.run.count) % P;      // first sample after the run
            const size_t r_end = (r.first + r.count) % P;
            const size_t gap_after = (r.first + P - end) % P;       // run … gap … r
            const size_t gap_before = (q.run.first + P - r_end) % P;  // r … gap … run
            if (gap_after < gap_before && dart_gap(end, gap_after)) {
              q.run.count += gap_after + r.count;
              grew = true;
            } else if (gap_before <= gap_after && dart_gap(r_end, gap_before)) {
              q.run.first = r.first;
              q.run.count += gap_before + r.count;
              grew = true;
            } else {
              continue;
            }
            mark(r);
            break;
          }
        }
      }
      const SampleRun before = q.run;
      q.run = grow_to_corners(q.run, q.peak, *q.pos, partner_cm, corners_of(panel), kMaxGrow, kCornerCm);
      for (size_t c = 0; c < q.run.count; ++c) {
        const size_t i = (q.run.first + c) % P;
        if ((i + P - before.first) % P >= before.count) lit[i] = 1;  // grown to a corner
      }
      q.lit.assign(q.run.count, 0);
      size_t lit_count = 0;
      for (size_t c = 0; c < q.run.count; ++c) lit_count += q.lit[c] = lit[(q.run.first + c) % P];
      // The run the partner lights on the members is neither of their ring sides.
      const size_t m = mid_of(q.member_run);
      if (inside(ring.sides[0][0], m) || inside(ring.sides[0][1], m)) continue;
      q.length_cm = static_cast<double>(lit_count) * spacing;
      double none = 1;
      for (int member : ring.members) none *= 1 - connectivity[static_cast<size_t>(panel)][static_cast<size_t>(member)];
      q.any = 1 - none;
      partners.push_back(std::move(q));
    }
    // Rows: partners lighting the same member run.
    std::sort(partners.begin(), partners.end(),
              [](const Partner& x, const Partner& y) { return x.length_cm > y.length_cm; });
    std::vector<std::vector<size_t>> rows;
    for (size_t j = 0; j < partners.size(); ++j) {
      bool placed = false;
      for (auto& row : rows) {
        const SampleRun& w = partners[row[0]].member_run;
        const SampleRun& v = partners[j].member_run;
        if (2 * run_overlap(v, w, S) >= std::min(v.count, w.count)) {
          row.push_back(j);
          placed = true;
          break;
        }
      }
      if (!placed) rows.push_back({j});
    }

    std::set<size_t> drop;
    std::vector<PairEvidence> added;
    for (const auto& row : rows) {
      const size_t J = row.size();
      if (J > 6) continue;
      std::vector<float> member_row(S, 0.0f);
      for (size_t j : row)
        for (size_t i = 0; i < S; ++i) member_row[i] = std::max(member_row[i], partners[j].member_peak[i]);
      SampleRun w = longest(runs_above(member_row, threshold, member_spacing, min_run_cm));
      if (w.count == 0) continue;
      w = grow_to_corners(w, member_row, *member_pos[0], member_cm, corners_of(ring.members[0]), kMaxGrow, kCornerCm);
      const double ell = static_cast<double>(w.count) * member_spacing;
      double total_partner = 0;
      for (size_t j : row) total_partner += partners[j].length_cm;
      const double scale = total_partner / (static_cast<double>(N) * ell);
      if (scale > max_length_ratio || scale < 1 / max_length_ratio) continue;
      // Along the partners' loops the members come in ring order, or reversed when the member run
      // ends at the corner of the member's second side (which meets the next member's first).
      const size_t w_end = (w.first + w.count - 1) % S;
      auto ahead = [&](const SampleRun& r) { return (mid_of(r) + S - w_end) % S; };
      const bool reversed = ahead(ring.sides[0][1]) < ahead(ring.sides[0][0]);
      std::vector<size_t> order(N);
      for (size_t t = 0; t < N; ++t) order[t] = reversed ? (N - t) % N : t;
      // The partners' cyclic order: the one whose run ends are best linked by the partners' pairs.
      auto end_reading = [&](const Partner& q, int other, bool at_end) {
        const double L = boundaries[static_cast<size_t>(q.panel)].length();
        const size_t P = q.pos->size();
        const size_t i_end = at_end ? (q.run.first + q.run.count - 1) % P : q.run.first;
        const double at = (*q.pos)[i_end];
        for (const PairEvidence& e : evidence) {
          if (!((e.panel_a == q.panel && e.panel_b == other) || (e.panel_b == q.panel && e.panel_a == other))) continue;
          const BoundaryEvidence& side = e.panel_a == q.panel ? e.a : e.b;
          if (side.prob.size() != P) return 0.0;
          double best = 0;
          for (size_t i = 0; i < P; ++i) {
            double d = std::abs(side.position_cm[i] - at);
            d = std::min(d, L - d);
            if (d <= link_cm) best = std::max(best, static_cast<double>(side.prob[i]));
          }
          return best * e.pair_probability;
        }
        return 0.0;
      };
      std::vector<size_t> cyc(row.begin(), row.end());
      if (J >= 3) {
        std::vector<size_t> best_order = cyc;
        double best_score = -1;
        std::sort(cyc.begin() + 1, cyc.end());
        do {
          double score = 0;
          for (size_t j = 0; j < J; ++j) {
            const Partner& x = partners[cyc[j]];
            const Partner& y = partners[cyc[(j + 1) % J]];
            score += end_reading(x, y.panel, true) + end_reading(y, x.panel, false);
          }
          if (score > best_score) {
            best_score = score;
            best_order = cyc;
          }
        } while (std::next_permutation(cyc.begin() + 1, cyc.end()));
        cyc = best_order;
      }
      // Where the path starts, the members start: at the longest partner that does not follow its
      // mirror twin (a side seam, not the centre front or back between two halves). Partners of
      // one length used to be taken in the order of float noise in their lengths.
      if (J >= 2) {
        size_t first = 0;
        double first_cm = -1;
        for (size_t j = 0; j < J; ++j) {
          const Partner& x = partners[cyc[j]];
          const double lx = boundaries[static_cast<size_t>(x.panel)].length();
          const double lp = boundaries[static_cast<size_t>(partners[cyc[(j + J - 1) % J]].panel)].length();
          if (std::abs(lx - lp) <= 1e-3 * std::max(lx, lp)) continue;
          if (x.length_cm > first_cm + 1e-6 * x.length_cm) {
            first = j;
            first_cm = x.length_cm;
          }
        }
        std::rotate(cyc.begin(), cyc.begin() + static_cast<long>(first), cyc.end());
      }
      // Lay both end to end on one path, the members' scaled to the partners' length.
      double start = 0;
      std::vector<PairEvidence> made;
      for (size_t j : cyc) {
        const Partner& q = partners[j];
        const double L = boundaries[static_cast<size_t>(q.panel)].length();
        const double lo = start, hi = start + q.length_cm;
        start = hi;
        const double partner_spacing = L / static_cast<double>(q.pos->size());
        for (size_t t = 0; t < N; ++t) {
          const size_t member = order[t];
          const double m_lo = static_cast<double>(t) * ell * scale, m_hi = m_lo + ell * scale;
          if (std::min(hi, m_hi) - std::max(lo, m_lo) < min_run_cm) continue;
          BoundaryEvidence ps, ms;
          ps.position_cm = *q.pos;
          ps.prob.assign(q.pos->size(), 0.0f);
          ms.position_cm = *member_pos[member];
          ms.prob.assign(S, 0.0f);
          size_t on_p = 0, on_m = 0;
          double along = 0;  // along the partner's path: its sewn samples only (darts stepped over)
          for (size_t c = 0; c < q.run.count; ++c) {
            const size_t i = (q.run.first + c) % q.pos->size();
            if (!q.lit[c]) continue;  // a dart's stretch
            const double x = lo + along + 0.5 * partner_spacing;
            along += partner_spacing;
            if (x >= m_lo && x < m_hi) {
              ps.prob[i] = q.peak[i];
              ++on_p;
            }
          }
          // The member's run is sewn running opposite to the partner's: its end meets the path first.
          for (size_t c = 0; c < w.count; ++c) {
            const size_t i = (w.first + c) % S;
            const double o = along_run(*member_pos[member], w.first, i, member_cm) + 0.5 * member_spacing;
            const double x = m_lo + (ell - o) * scale;
            if (x >= lo && x < hi) {
              ms.prob[i] = member_row[i];
              ++on_m;
            }
          }
          if (on_p == 0 || on_m == 0) continue;
          PairEvidence e;
          const int pm = ring.members[member];
          e.panel_a = std::min(q.panel, pm);
          e.panel_b = std::max(q.panel, pm);
          e.a = q.panel < pm ? std::move(ps) : std::move(ms);
          e.b = q.panel < pm ? std::move(ms) : std::move(ps);
          e.pair_probability = q.any;
          made.push_back(std::move(e));
        }
      }
      if (made.empty()) continue;
      for (size_t j : row)
        for (const auto& [t, k] : by_partner[partners[j].panel]) drop.insert(k);
      for (auto& e : made) added.push_back(std::move(e));
      ++shared;
    }
    if (drop.empty()) continue;
    std::vector<PairEvidence> kept;
    for (size_t k = 0; k < evidence.size(); ++k)
      if (!drop.count(k)) kept.push_back(std::move(evidence[k]));
    for (auto& e : added) kept.push_back(std::move(e));
    evidence = std::move(kept);
  }
  return shared;
}

std::vector<std::vector<double>> real_vertices(const std::vector<raster::CanonicalBoundary>& panels, double turn_deg) {
  std::vector<std::vector<double>> out;
  for (const raster::CanonicalBoundary& b : panels) {
    // Stored positions wrap at the stored loop's length (the canonical loop's differs from it by
    // the rounding of Bézier control points, ~1e-6 cm: the corner at stored 0 was lost with it).
    const double loop = b.stored_length();
    auto ends = [&](int j) {
      const auto& piece = b.pieces()[static_cast<size_t>(j)];
      return std::array<double, 2>{std::fmod(piece.stored_from_cm, loop),
                                   std::fmod(piece.stored_from_cm + piece.stored_len_cm, loop)};
    };
    auto same = [&](double x, double y) {
      const double d = std::abs(x - y);
      return std::min(d, loop - d) < 1e-4;
    };
    std::vector<double> v;
    const int n = b.piece_count();
    for (int j = 0; j < n; ++j) {
      if (b.turn_deg(j) < turn_deg) continue;
      // The junction of pieces j − 1 and j: the stored end the two share (the canonical loop may
      // run against the stored one).
      const auto here = ends(j), before = ends((j + n - 1) % n);
      for (double x : here)
        if (n == 1 || same(x, before[0]) || same(x, before[1])) {
          v.push_back(same(x, 0.0) ? 0.0 : x);  // the loop's start as 0, not as its length
          break;
        }
    }
    std::sort(v.begin(), v.end());
    out.push_back(std::move(v));
  }
  return out;
}

// Mean distance (cm) between neighbouring samples of a reading (1 without positions).
double sample_spacing(const BoundaryEvidence& r) {
  const size_t S = r.position_cm.size();
  if (S < 2 || S != r.prob.size()) return 1.0;
  return std::max(1e-6, (r.position_cm.back() - r.position_cm.front()) / static_cast<double>(S - 1));
}

// Length (cm) of the samples of a reading at or above the threshold.
double lit_length(const BoundaryEvidence& r, double threshold) {
  size_t on = 0;
  for (float v : r.prob) on += v >= threshold;
  return static_cast<double>(on) * sample_spacing(r);
}

/// Per panel: stage 1 reads it as a collar (a band for orient_by_junctions).
std::vector<bool> collars(const std::vector<int>& labels) {
  std::vector<bool> out(labels.size());
  for (size_t i = 0; i < labels.size(); ++i) out[i] = labels[i] == static_cast<int>(PanelLabel::kCollar);
  return out;
}

enum class TwinShare { kNone, kRest, kSplit };

// What the loser of a twin competition on panel `shared` keeps (TwinOptions::keep_remainder,
// split_shared): the rest of its claim beyond the winner's stretch, when that is long enough to be a
// seam of the loser's own lit length; or, where the winner's one stretch is as long as the two
// twins' own lit lengths together (and longer than the winner's alone), a share of that stretch —
// a one-piece waistband lit whole for the front and for the back skirt is cut in two at the length
// of the front's waist, the cut's order the one the two readings support better.
TwinShare share_twin_claim(PairEvidence& winner, PairEvidence& loser, int shared, const TwinOptions& o,
                           bool may_split) {
  if (!o.keep_remainder) return TwinShare::kNone;
  const bool la = shared == loser.panel_a, wa = shared == winner.panel_a;
  std::vector<float>& claim = la ? loser.a.prob : loser.b.prob;
  std::vector<float>& taken = wa ? winner.a.prob : winner.b.prob;
  const BoundaryEvidence& shared_side = la ? loser.a : loser.b;
  const double spacing = sample_spacing(shared_side);
  const double loser_own = lit_length(la ? loser.b : loser.a, 0.5);
  const double winner_own = lit_length(wa ? winner.b : winner.a, 0.5);
  const double taken_cm = lit_length(wa ? winner.a : winner.b, 0.5);
  size_t rest = 0;
  for (size_t k = 0; k < claim.size(); ++k) rest += claim[k] >= 0.5f && taken[k] < 0.5f;
  const double rest_cm = static_cast<double>(rest) * spacing;
  if (std::getenv("SEAMNET_DEBUG_EVIDENCE"))
    std::fprintf(stderr, "  rest %.1f own %.1f taken %.1f winner own %.1f\n", rest_cm, loser_own, taken_cm, winner_own);
  if (taken_cm < o.remainder_min_cm || loser_own <= 0) return TwinShare::kNone;
  if (rest_cm >= o.remainder_min_cm && rest_cm >= loser_own / o.remainder_max_ratio &&
      rest_cm <= loser_own * o.remainder_max_ratio) {
    for (size_t k = 0; k < claim.size(); ++k)
      if (taken[k] >= 0.5f) claim[k] = std::min(claim[k], 1.0f - taken[k]);
    return TwinShare::kRest;
  }
  if (!o.split_shared || !may_split || winner_own <= 0 || winner_own > o.split_max_share * taken_cm ||
      std::abs(winner_own + loser_own - taken_cm) > o.split_tolerance * taken_cm)
    return TwinShare::kNone;
  const std::vector<SampleRun> runs = runs_above(taken, 0.5, spacing, 0.0);
  if (runs.size() != 1) return TwinShare::kNone;
  const size_t S = taken.size(), len = runs[0].count;
  const size_t head = static_cast<size_t>(std::lround(static_cast<double>(len) * winner_own / (winner_own + loser_own)));
  if (head == 0 || head >= len) return TwinShare::kNone;
  // Order A: the winner's share first along the run; order B: the loser's first.
  auto at = [&](size_t i) { return (runs[0].first + i) % S; };
  double a = 0, b = 0;
  for (size_t i = 0; i < len; ++i) {
    a += i < head ? taken[at(i)] : claim[at(i)];
    b += i < len - head ? claim[at(i)] : taken[at(i)];
  }
  const bool winner_first = a >= b;
  std::vector<float> mine(S, 0.0f);
  for (size_t i = 0; i < len; ++i) {
    const size_t k = at(i);
    const bool winners = winner_first ? i < head : i >= len - head;
    if (winners) continue;
    mine[k] = std::max(claim[k], taken[k]);
    taken[k] = 0.0f;
  }
  claim = std::move(mine);
  return TwinShare::kSplit;
}

int exchange_collar_partners(std::vector<PairEvidence>& evidence, const std::vector<int>& labels,
                             const std::vector<int>& groups, double mismatch, double agreement) {
  // A collar: labelled so, or a copy (same group) of a panel labelled so — stage 1 may read one of
  // two identical collar halves as something else.
  const std::vector<bool> labelled = collars(labels);
  std::vector<bool> is = labelled;
  if (groups.size() == labels.size())
    for (size_t p = 0; p < labels.size(); ++p)
      for (size_t q = 0; q < labels.size() && labelled[p]; ++q)
        if (groups[q] == groups[p]) is[q] = true;
  auto collar = [&](int p) { return p >= 0 && static_cast<size_t>(p) < is.size() && is[static_cast<size_t>(p)]; };
  // Per pair: its collar side and its other side, or none (−1).
  struct Side {
    int collar = -1, other = -1;
    double collar_cm = 0, other_cm = 0;
  };
  std::vector<Side> sides(evidence.size());
  for (size_t k = 0; k < evidence.size(); ++k) {
    const PairEvidence& e = evidence[k];
    if (e.panel_a == e.panel_b || collar(e.panel_a) == collar(e.panel_b)) continue;
    const bool a_is = collar(e.panel_a);
    sides[k] = {a_is ? e.panel_a : e.panel_b, a_is ? e.panel_b : e.panel_a, lit_length(a_is ? e.a : e.b, 0.5),
                lit_length(a_is ? e.b : e.a, 0.5)};
  }
  auto off = [](double x, double y) { return std::abs(x - y) / std::max({x, y, 1e-9}); };
  struct Exchange {
    size_t x, y;
    double gain;
  };
  std::vector<Exchange> exchanges;
  for (size_t x = 0; x < evidence.size(); ++x)
    for (size_t y = x + 1; y < evidence.size(); ++y) {
      const Side &u = sides[x], &v = sides[y];
      if (u.collar < 0 || v.collar < 0 || u.collar == v.collar || u.other == v.other) continue;
      if (u.collar_cm <= 0 || v.collar_cm <= 0) continue;
      const double before = std::min(off(u.collar_cm, u.other_cm), off(v.collar_cm, v.other_cm));
      const double after = std::max(off(u.collar_cm, v.other_cm), off(v.collar_cm, u.other_cm));
      if (before >= mismatch && after <= agreement) exchanges.push_back({x, y, before - after});
    }
  std::stable_sort(exchanges.begin(), exchanges.end(), [](const Exchange& p, const Exchange& q) { return p.gain > q.gain; });
  std::vector<bool> used(evidence.size(), false);
  int count = 0;
  for (const Exchange& c : exchanges) {
    if (used[c.x] || used[c.y]) continue;
    used[c.x] = used[c.y] = true;
    // (collar u, other u) and (collar v, other v) become (collar u, other v) and (collar v, other u),
    // each side keeping its own reading.
    const PairEvidence ex = evidence[c.x], ey = evidence[c.y];
    auto side_of = [](const PairEvidence& e, int p) -> const BoundaryEvidence& { return p == e.panel_a ? e.a : e.b; };
    auto make = [&](const PairEvidence& from_collar, int collar_panel, const PairEvidence& from_other, int other_panel) {
      PairEvidence e;
      e.panel_a = std::min(collar_panel, other_panel);
      e.panel_b = std::max(collar_panel, other_panel);
      e.a = side_of(e.panel_a == collar_panel ? from_collar : from_other, e.panel_a);
      e.b = side_of(e.panel_b == collar_panel ? from_collar : from_other, e.panel_b);
      // The two pairs' belief moves with their evidence: the stronger of the two.
      e.pair_probability = std::max(from_collar.pair_probability, from_other.pair_probability);
      return e;
    };
    const Side &u = sides[c.x], &v = sides[c.y];
    evidence[c.x] = make(ex, u.collar, ey, v.other);
    evidence[c.y] = make(ey, v.collar, ex, u.other);
    ++count;
  }
  return count;
}

int resolve_twin_claims(std::vector<PairEvidence>& evidence, const std::vector<double>& perimeter_cm,
                        const std::vector<double>& area_cm2, const std::vector<std::vector<double>>& vertices,
                        const Pattern& pattern, const std::vector<Boundary>& boundaries,
                        const ReconstructOptions& reconstruct, const TwinOptions& o, const std::vector<int>& copies,
                        const std::vector<PairEvidence>* context, const std::vector<int>& labels) {
  if (evidence.size() < 2) return 0;
  SEAMNET_CHECK(perimeter_cm.size() == pattern.panels.size() && area_cm2.size() == pattern.panels.size() &&
                    vertices.size() == pattern.panels.size() && boundaries.size() == pattern.panels.size(),
                "resolve_twin_claims: per-panel inputs of different sizes");
  auto near = [](double x, double y, double tol) { return std::abs(x - y) <= tol * std::max(std::abs(x), std::abs(y)); };
  auto twins = [&](int x, int y, double tol) {
    return near(perimeter_cm[static_cast<size_t>(x)], perimeter_cm[static_cast<size_t>(y)], tol) &&
           near(area_cm2[static_cast<size_t>(x)], area_cm2[static_cast<size_t>(y)], tol);
  };
  // The lengths an interval can have with each end moved to a vertex within reach (an end with no
  // vertex in reach stays).
  auto lengths = [&](int panel, const BoundaryInterval& iv) {
    const double loop = boundaries[static_cast<size_t>(panel)].length();
    const double reach = std::max(o.min_end_shift_cm, std::min(o.max_end_shift_cm, 0.25 * iv.length_cm));
    auto ends = [&](double x) {
      std::vector<double> out;
      for (double v : vertices[static_cast<size_t>(panel)]) {
        const double d = std::fmod(std::abs(v - x), loop);
        if (std::min(d, loop - d) <= reach) out.push_back(v);
      }
      if (out.empty()) out.push_back(x);
      return out;
    };
    std::vector<double> out;
    for (double s0 : ends(iv.start_cm))
      for (double s1 : ends(iv.start_cm + iv.length_cm)) {
        const double len = std::fmod(s1 - s0 + 2 * loop, loop);
        if (len > 0.5 * iv.length_cm && len < 1.5 * iv.length_cm) out.push_back(len);
      }
    if (out.empty()) out.push_back(iv.length_cm);
    return out;
  };
  // Relative length mismatch of a pair's seams reconstructed from its evidence alone; < 0: none.
  std::vector<double> mismatch(evidence.size(), -2.0);
  auto score = [&](size_t k) {
    if (mismatch[k] > -2.0) return mismatch[k];
    double diff = 0, total = 0;
    for (const Seam& s : reconstruct_seams(pattern, boundaries, {evidence[k]}, reconstruct).seams) {
      double best = std::numeric_limits<double>::infinity(), longer = 0;
      for (double la : lengths(s.panel_a, s.a))
        for (double lb : lengths(s.panel_b, s.b))
          if (std::abs(la - lb) < best) best = std::abs(la - lb), longer = std::max(la, lb);
      diff += best;
      total += longer;
    }
    return mismatch[k] = total > 0 ? diff / total : -1.0;
  };
  auto reading = [](const PairEvidence& e, int p) -> const std::vector<float>& {
    return p == e.panel_a ? e.a.prob : e.b.prob;
  };
  auto partner = [](const PairEvidence& e, int p) { return p == e.panel_a ? e.panel_b : e.panel_a; };
  std::vector<bool> clockwise;
  for (const Boundary& b : boundaries) clockwise.push_back(b.is_clockwise());
  SEAMNET_CHECK(copies.empty() || copies.size() == boundaries.size(), "resolve_twin_claims: " << copies.size()
                                                                         << " copy groups for " << boundaries.size() << " panels");
  const std::vector<bool> collar = collars(labels);
  auto is_collar = [&](int q) { return static_cast<size_t>(q) < collar.size() && collar[static_cast<size_t>(q)]; };
  struct Competition {
    size_t winner, loser;
    double decisiveness;
    int shared;  // the panel both claim
  };
  std::vector<Competition> competitions;
  for (size_t x = 0; x < evidence.size(); ++x)
    for (size_t y = x + 1; y < evidence.size(); ++y) {
      const PairEvidence &ex = evidence[x], &ey = evidence[y];
      if (ex.panel_a == ex.panel_b || ey.panel_a == ey.panel_b) continue;
      for (int p : {ex.panel_a, ex.panel_b}) {
        if (p != ey.panel_a && p != ey.panel_b) continue;
        const int qx = partner(ex, p), qy = partner(ey, p);
        if (qx == qy) continue;
        const bool cw_p = clockwise[static_cast<size_t>(p)], cw_x = clockwise[static_cast<size_t>(qx)],
                   cw_y = clockwise[static_cast<size_t>(qy)];
        const bool by_loop = o.by_loop_direction && cw_x != cw_y;
        const bool twin = twins(qx, qy, by_loop ? o.loop_tolerance : o.tolerance);
        // Two collar pieces that are no twins (a collar's front and its back): GarmentCode never
        // gathers a collar or a hood, so their lengths decide too, with wider bounds.
        const bool collars = !twin && o.collar_lengths && is_collar(qx) && is_collar(qy);
        if (!twin && !collars) continue;
        const std::vector<float>&rx = reading(ex, p), &ry = reading(ey, p);
        SEAMNET_CHECK(rx.size() == ry.size(), "evidence of one panel read at different samples");
        size_t on_x = 0, on_y = 0, both = 0;
        for (size_t k = 0; k < rx.size(); ++k) {
          on_x += rx[k] >= 0.5f;
          on_y += ry[k] >= 0.5f;
          both += rx[k] >= 0.5f && ry[k] >= 0.5f;
        }
        const size_t smaller = std::min(on_x, on_y);
        if (smaller == 0 || static_cast<double>(both) < o.min_overlap * static_cast<double>(smaller)) continue;
        if (twin && by_loop) {  // decided before any length comparison
          // A copy of p (identical and drawn the same way) against a twin drawn the other way: the
          // halves of a tube (a cuff's front and back) are sewn to each other, not two fronts.
          auto copy_of_p = [&](int q) {
            return !copies.empty() && copies[static_cast<size_t>(q)] == copies[static_cast<size_t>(p)] &&
                   clockwise[static_cast<size_t>(q)] == cw_p;
          };
          const bool x_wins = copy_of_p(qx) != copy_of_p(qy) ? !copy_of_p(qx) : cw_x == cw_p;
          competitions.push_back({x_wins ? x : y, x_wins ? y : x, 2.0, p});
          continue;
        }
        const double mx = score(x), my = score(y);
        const double exact = twin ? o.exact : o.collar_exact, margin = twin ? o.margin : o.collar_margin;
        if (mx < 0 || my < 0 || std::min(mx, my) > exact || std::abs(mx - my) < margin) continue;
        competitions.push_back({mx > my ? y : x, mx > my ? x : y, std::abs(mx - my), p});
      }
    }
  std::stable_sort(competitions.begin(), competitions.end(),
                   [](const Competition& u, const Competition& v) { return u.decisiveness > v.decisiveness; });
  // A competition counts only while neither side has been dropped: the winner of an earlier, more
  // decisive one might be the loser here, and its loser no longer claims anything.
  std::vector<bool> dropped(evidence.size(), false), trimmed(evidence.size(), false);
  std::vector<Competition> decided;
  int count = 0;
  for (const Competition& c : competitions) {
    if (dropped[c.winner] || dropped[c.loser] || trimmed[c.loser]) continue;
    ++count;
    decided.push_back(c);
    if (std::getenv("SEAMNET_DEBUG_EVIDENCE"))
      std::fprintf(stderr, "twin: %d-%d beats %d-%d on %d (%.3f)\n", evidence[c.winner].panel_a, evidence[c.winner].panel_b,
                   evidence[c.loser].panel_a, evidence[c.loser].panel_b, c.shared, c.decisiveness);
    // Does another pair claim most of the loser's own side? (Its twin's band half, gathered onto
    // the other skirt half: the loser is that pair's rival, not a second part of this seam.)
    const PairEvidence& l = evidence[c.loser];
    const int own = partner(l, c.shared);
    const std::vector<float>& own_reading = reading(l, own);
    auto claims_own = [&](const PairEvidence& e) {
      if (e.panel_a == e.panel_b || (e.panel_a != own && e.panel_b != own)) return false;
      if (std::minmax(e.panel_a, e.panel_b) == std::minmax(l.panel_a, l.panel_b)) return false;
      const std::vector<float>& r = reading(e, own);
      size_t mine = 0, both = 0;
      for (size_t i = 0; i < r.size() && i < own_reading.size(); ++i) {
        mine += own_reading[i] >= 0.5f;
        both += own_reading[i] >= 0.5f && r[i] >= 0.5f;
      }
      return mine > 0 && 2 * both >= mine;
    };
    bool elsewhere = false;
    for (size_t k = 0; k < evidence.size() && !elsewhere; ++k) elsewhere = !dropped[k] && claims_own(evidence[k]);
    if (context)
      for (const PairEvidence& e : *context) elsewhere = elsewhere || claims_own(e);
    // Split only a waistband (stage 1's label): a bodice's neckline lit for both collar halves is
    // no waist shared by two halves.
    const bool band = static_cast<size_t>(c.shared) < labels.size() &&
                      labels[static_cast<size_t>(c.shared)] == static_cast<int>(PanelLabel::kWaistband);
    switch (share_twin_claim(evidence[c.winner], evidence[c.loser], c.shared, o, band && !elsewhere)) {
      case TwinShare::kNone:
        dropped[c.loser] = true;
        if (o.winner_takes_probability && band)
          evidence[c.winner].rival_probability =
              std::max(evidence[c.winner].rival_probability, evidence[c.loser].pair_probability);
        break;
      case TwinShare::kRest:
        trimmed[c.loser] = true;
        break;
      case TwinShare::kSplit:
        trimmed[c.loser] = trimmed[c.winner] = true;
        break;
    }
  }
  // Two skirt pieces on two waistband halves: where the winner (s, w) beat (s, l) on the waistband
  // s and (w, s2) on w, the pair left over, (l, s2), is the other half of that decision and passes
  // the floor with the two losers' probabilities too.
  if (o.winner_takes_probability) {
    auto other = [&](const PairEvidence& e, int p) { return e.panel_a == p ? e.panel_b : e.panel_a; };
    for (const Competition& c1 : decided) {
      if (!dropped[c1.loser] || static_cast<size_t>(c1.shared) >= labels.size() ||
          labels[static_cast<size_t>(c1.shared)] != static_cast<int>(PanelLabel::kWaistband))
        continue;
      const int w = other(evidence[c1.winner], c1.shared), l = other(evidence[c1.loser], c1.shared);
      for (const Competition& c2 : decided) {
        if (c2.winner != c1.winner || c2.shared != w || !dropped[c2.loser]) continue;
        const int s2 = other(evidence[c2.loser], w);
        for (size_t k = 0; k < evidence.size(); ++k) {
          PairEvidence& e = evidence[k];
          if (dropped[k] || std::minmax(e.panel_a, e.panel_b) != std::minmax(l, s2)) continue;
          e.rival_probability = std::max(
              {e.rival_probability, evidence[c1.loser].pair_probability, evidence[c2.loser].pair_probability});
        }
      }
    }
  }
  std::vector<PairEvidence> kept;
  for (size_t k = 0; k < evidence.size(); ++k)
    if (!dropped[k]) kept.push_back(std::move(evidence[k]));
  evidence = std::move(kept);
  return count;
}

// The separate stretches ("slots") of a partner's boundary that congruent copies claim — one V cut
// of a hem per godet insert: the runs of their strongest reading ≥ threshold, runs closer than
// `join_cm` joined, each kept when its length is within [1/max_ratio, max_ratio] × the copies' own
// lit length. Empty unless there are at least two.
std::vector<SampleRun> copy_slots(const std::vector<const BoundaryEvidence*>& readings, double copy_cm,
                                  double threshold, double join_cm, double max_ratio,
                                  const std::vector<double>* corners = nullptr) {
  if (readings.empty() || copy_cm <= 0) return {};
  const size_t S = readings.front()->prob.size();
  std::vector<float> peak(S, 0.0f);
  for (const BoundaryEvidence* r : readings) {
    if (r->prob.size() != S) return {};
    for (size_t i = 0; i < S; ++i) peak[i] = std::max(peak[i], r->prob[i]);
  }
  const double spacing = sample_spacing(*readings.front());
  std::vector<SampleRun> runs = runs_above(peak, threshold, spacing, 0.0);
  // Join runs whose gap is shorter than join_cm (cyclically: the last may join the first).
  std::vector<SampleRun> joined;
  for (const SampleRun& r : runs) {
    if (!joined.empty()) {
      SampleRun& last = joined.back();
      const size_t gap = (r.first + S - (last.first + last.count) % S) % S;
      if (static_cast<double>(gap) * spacing < join_cm) {
        last.count += gap + r.count;
        continue;
      }
    }
    joined.push_back(r);
  }
  if (joined.size() >= 2) {
    SampleRun& last = joined.back();
    const size_t gap = (joined.front().first + S - (last.first + last.count) % S) % S;
    if (static_cast<double>(gap) * spacing < join_cm) {
      last.count += gap + joined.front().count;
      joined.erase(joined.begin());
    }
  }
  std::vector<SampleRun> slots;
  const std::vector<double>& pos = readings.front()->position_cm;
  const double loop = pos.empty() ? 0.0 : pos.back() + spacing;
  for (const SampleRun& r : joined) {
    const double ratio = static_cast<double>(r.count) * spacing / copy_cm;
    if (ratio >= 1.0 / max_ratio && ratio <= max_ratio && r.count < S) {
      slots.push_back(r);
      continue;
    }
    // A run several copies long (V cuts side by side filling a hem, the maps lit across them
    // all): its V cuts, three corners whose two stretches are equal (to 10 %) and together one
    // copy long (to 30 %), become the slots.
    if (corners == nullptr || corners->size() < 3 || ratio < 1.5 || pos.size() != S || loop <= 0) {
      if (r.count >= S) return {};  // the whole outline: no separate stretches
      continue;
    }
    std::vector<double> c = *corners;
    std::sort(c.begin(), c.end());
    const double from = pos[r.first], run_cm = static_cast<double>(r.count) * spacing;
    // A cut may reach past the run's ends by a quarter of a copy (the maps fade before corners).
    const double reach = std::max(join_cm, 0.25 * copy_cm);
    auto inside = [&](double x) {  // distance along the run from its start (< 0 before it)
      const double d = std::fmod(x - from + 2 * loop, loop);
      return d <= run_cm + reach ? d : (d >= loop - reach ? d - loop : -1e9);
    };
    const size_t m = c.size();
    std::vector<SampleRun> cuts;
    for (size_t k = 0; k < m; ++k) {
      const double c0 = c[k], c1 = c[(k + 1) % m] + (k + 1 >= m ? loop : 0.0);
      const double c2 = c[(k + 2) % m] + (k + 2 >= m ? loop : 0.0);
      const double l1 = c1 - c0, l2 = c2 - c1;
      if (l1 <= 0 || l2 <= 0 || std::abs(l1 - l2) > 0.1 * std::max(l1, l2)) continue;
      if (l1 + l2 < copy_cm / 1.3 || l1 + l2 > copy_cm * 1.3) continue;
      if (inside(c0) < -reach || inside(std::fmod(c2, loop)) < -reach) continue;
      // The samples from c0 to c2.
      size_t first = S, count = 0;
      for (size_t i = 0; i < S; ++i) {
        const double d = std::fmod(pos[i] - c0 + 2 * loop, loop);
        if (d <= l1 + l2) {
          if (first == S || std::fmod(pos[first] - c0 + 2 * loop, loop) > d) first = i;
          ++count;
        }
      }
      if (count == 0) continue;
      if (!cuts.empty()) {  // cuts do not overlap (a V's second half and the next V's first)
        const SampleRun& last = cuts.back();
        if (run_overlap(last, {first, count}, S) > 0) continue;
      }
      cuts.push_back({first, count});
    }
    if (cuts.size() >= 2)
      for (const SampleRun& v : cuts) slots.push_back(v);
    else if (r.count >= S)
      return {};
  }
  if (slots.size() < 2) return {};
  return slots;
}

int assign_interchangeable(std::vector<PairEvidence>& evidence, const std::vector<int>& group, double threshold,
                           const std::vector<std::vector<double>>& connectivity, int max_members, double link_probability,
                           const std::vector<bool>& clockwise, bool raise_tubes, bool copy_slots_apart,
                           bool chained_tubes, const std::vector<std::vector<double>>* corners) {
  const int n = static_cast<int>(group.size());
  std::map<int, std::vector<int>> members;
  for (int i = 0; i < n; ++i) members[group[static_cast<size_t>(i)]].push_back(i);
  // (group, partner) -> evidence index per copy.
  std::map<std::pair<int, int>, std::vector<size_t>> claims;
  for (size_t k = 0; k < evidence.size(); ++k) {
    const PairEvidence& e = evidence[k];
    if (e.panel_a == e.panel_b || e.panel_a >= n || e.panel_b >= n) continue;
    const int ga = group[static_cast<size_t>(e.panel_a)], gb = group[static_cast<size_t>(e.panel_b)];
    if (ga == gb) continue;
    auto fits = [&](int g) { return members[g].size() >= 2 && (max_members <= 0 || static_cast<int>(members[g].size()) <= max_members); };
    if (fits(gb)) claims[{gb, e.panel_a}].push_back(k);
    if (fits(ga)) claims[{ga, e.panel_b}].push_back(k);
  }
  auto copy_side = [&](size_t k, int g) -> const std::vector<float>& {
    return group[static_cast<size_t>(evidence[k].panel_a)] == g ? evidence[k].a.prob : evidence[k].b.prob;
  };
  auto partner_side = [&](size_t k, int g) -> const std::vector<float>& {
    return group[static_cast<size_t>(evidence[k].panel_a)] == g ? evidence[k].b.prob : evidence[k].a.prob;
  };
  auto count_on = [&](const std::vector<float>& r) {
    size_t c = 0;
    for (float v : r) c += v >= threshold;
    return c;
  };
  auto copy_reading = [&](size_t k, int g) -> const BoundaryEvidence& {
    return group[static_cast<size_t>(evidence[k].panel_a)] == g ? evidence[k].a : evidence[k].b;
  };
  auto partner_reading = [&](size_t k, int g) -> BoundaryEvidence& {
    return group[static_cast<size_t>(evidence[k].panel_a)] == g ? evidence[k].b : evidence[k].a;
  };
  struct Item {
    int group, partner;
    size_t strength;
    std::vector<size_t> pairs;
    bool slots = false;  // the copies claim ≥ 2 separate stretches of the partner, one copy long each
  };
  // Slots: a skirt panel with two V cuts takes two equal godet inserts, one per cut.
  constexpr double kSlotJoinCm = 2.0, kSlotMaxRatio = 1.6;
  constexpr double kSlotMinCopyShare = 0.4;  // an insert is sewn along most of its outline
  // The longest lit length of the copies' own readings (cm) and that copy's outline length.
  auto copy_length = [&](const std::vector<size_t>& pairs, int g) {
    double lit_cm = 0, loop_cm = 0;
    for (size_t k : pairs) {
      const BoundaryEvidence& own = copy_reading(k, g);
      const double lit = lit_length(own, threshold);
      if (lit > lit_cm) {
        lit_cm = lit;
        loop_cm = sample_spacing(own) * static_cast<double>(own.prob.size());
      }
    }
    return std::make_pair(lit_cm, loop_cm);
  };
  auto slots_of = [&](const std::vector<size_t>& pairs, int g, int partner) {
    const auto [copy_cm, copy_loop_cm] = copy_length(pairs, g);
    if (copy_cm < kSlotMinCopyShare * copy_loop_cm) return std::vector<SampleRun>{};
    std::vector<const BoundaryEvidence*> readings;
    for (size_t k : pairs) readings.push_back(&partner_reading(k, g));
    const std::vector<double>* partner_corners =
        corners != nullptr && static_cast<size_t>(partner) < corners->size() ? &(*corners)[static_cast<size_t>(partner)] : nullptr;
    return copy_slots(readings, copy_cm, threshold, kSlotJoinCm, kSlotMaxRatio, partner_corners);
  };
  std::vector<Item> items;
  for (auto& [key, pairs] : claims) {
    if (pairs.size() < 2) continue;
    size_t strength = 0;
    for (size_t k : pairs) strength = std::max(strength, count_on(partner_side(k, key.first)));
    const bool slots = copy_slots_apart && !slots_of(pairs, key.first, key.second).empty();
    items.push_back({key.first, key.second, strength, pairs, slots});
  }
  // Partners with slots share out their copies first; then by strength.
  std::stable_sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
    return x.slots != y.slots ? x.slots : x.strength > y.strength;
  });
  std::set<int> spread;  // groups whose copies went to slots
  std::map<int, std::vector<bool>> taken;  // per copy
  std::vector<bool> removed(evidence.size(), false);
  int count = 0;
  auto copy_of = [&](size_t k, int g) {
    return group[static_cast<size_t>(evidence[k].panel_a)] == g ? evidence[k].panel_a : evidence[k].panel_b;
  };
  for (const Item& it : items) {
    // With loop directions: the copies whose loop runs as the partner's are tried first.
    std::vector<size_t> order(it.pairs.size());
    std::iota(order.begin(), order.end(), size_t{0});
    if (clockwise.size() == static_cast<size_t>(n)) {
      const bool cw = clockwise[static_cast<size_t>(it.partner)];
      std::stable_partition(order.begin(), order.end(), [&](size_t m) {
        return clockwise[static_cast<size_t>(copy_of(it.pairs[m], it.group))] == cw;
      });
    }
    auto taken_share = [&](size_t k) {
      const std::vector<float>& r = copy_side(k, it.group);
      auto& t = taken[copy_of(k, it.group)];
      if (t.empty()) t.assign(r.size(), false);
      size_t on = 0, overlap = 0;
      for (size_t i = 0; i < r.size(); ++i)
        if (r[i] >= threshold) {
          ++on;
          overlap += t[i];
        }
      return on > 0 ? static_cast<double>(overlap) / static_cast<double>(on) : 1.0;
    };
    auto take = [&](size_t k) {
      const std::vector<float>& r = copy_side(k, it.group);
      auto& t = taken[copy_of(k, it.group)];
      for (size_t i = 0; i < r.size(); ++i)
        if (r[i] >= threshold) t[i] = true;
    };
    if (it.slots) {
      // The copies still free (less than half of their own outline taken) share out the slots,
      // the slots nearest a copy's length first; each keeps the partner's samples of its slot.
      std::vector<size_t> free;
      for (size_t m : order)
        if (!removed[it.pairs[m]] && taken_share(it.pairs[m]) < 0.5) free.push_back(it.pairs[m]);
      std::vector<SampleRun> slots = free.size() >= 2 ? slots_of(free, it.group, it.partner) : std::vector<SampleRun>{};
      if (!slots.empty()) {
        const double copy_cm = copy_length(free, it.group).first;
        const double spacing = sample_spacing(partner_reading(free.front(), it.group));
        std::stable_sort(slots.begin(), slots.end(), [&](const SampleRun& x, const SampleRun& y) {
          return std::abs(std::log(static_cast<double>(x.count) * spacing / copy_cm)) <
                 std::abs(std::log(static_cast<double>(y.count) * spacing / copy_cm));
        });
        const size_t kept = std::min(slots.size(), free.size());
        for (size_t j = 0; j < kept; ++j) {
          std::vector<float>& p = partner_reading(free[j], it.group).prob;
          std::vector<bool> in_slot(p.size(), false);
          for (size_t i = 0; i < slots[j].count; ++i) in_slot[(slots[j].first + i) % p.size()] = true;
          for (size_t i = 0; i < p.size(); ++i)
            if (!in_slot[i]) p[i] = 0.0f;
          take(free[j]);
        }
        for (size_t k : it.pairs)
          if (!removed[k] && std::find(free.begin(), free.begin() + static_cast<long>(kept), k) == free.begin() + static_cast<long>(kept)) {
            removed[k] = true;
            ++count;
          }
        spread.insert(it.group);
        continue;
      }
    }
    size_t best = 0;
    double best_overlap = 2.0;
    for (size_t m : order) {
      const size_t k = it.pairs[m];
      if (removed[k]) continue;
      const double share = taken_share(k);
      if (share < best_overlap) {
        best_overlap = share;
        best = m;
      }
      if (share < 0.5) break;
    }
    // Copies spread over slots are not given twice: a partner that finds them all taken keeps none.
    if (spread.count(it.group) && best_overlap >= 0.5) {
      for (size_t k : it.pairs)
        if (!removed[k]) {
          removed[k] = true;
          ++count;
        }
      continue;
    }
    const size_t keep = it.pairs[best];
    if (removed[keep]) continue;
    take(keep);
    for (size_t k : it.pairs)
      if (k != keep && !removed[k]) {
        removed[k] = true;
        ++count;
      }
  }
  // Tubes: two copies are sewn to each other only where their partners are (the same panel, a
  // likely pair, or copies already paired so) — the cuffs of one sleeve's two halves, not of two
  // sleeves.
  if (!connectivity.empty()) {
    std::vector<std::vector<int>> partners(static_cast<size_t>(n));
    for (size_t k = 0; k < evidence.size(); ++k) {
      const PairEvidence& e = evidence[k];
      if (removed[k] || e.panel_a == e.panel_b) continue;
      if (group[static_cast<size_t>(e.panel_a)] == group[static_cast<size_t>(e.panel_b)]) continue;
      partners[static_cast<size_t>(e.panel_a)].push_back(e.panel_b);
      partners[static_cast<size_t>(e.panel_b)].push_back(e.panel_a);
    }
    std::set<std::pair<int, int>> tubes;  // in-group pairs kept so far (a < b)
    auto tube_key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    // Partners that are copies of each other are linked only as a tube already kept: stage 1 rates
    // every pair of copies alike (the cuff skirts of a cuff's two halves, not of two cuffs).
    auto linked = [&](int g, int h, bool use_tubes) {
      for (int q : partners[static_cast<size_t>(g)])
        for (int r : partners[static_cast<size_t>(h)]) {
          if (q == r) return true;
          const bool copies = chained_tubes && group[static_cast<size_t>(q)] == group[static_cast<size_t>(r)];
          if (!copies && connectivity[static_cast<size_t>(q)][static_cast<size_t>(r)] >= link_probability) return true;
          if ((use_tubes || copies) && tubes.count(tube_key(q, r))) return true;
        }
      return false;
    };
    auto on_tube = [&](int g, int h) {
      for (int q : partners[static_cast<size_t>(g)])
        for (int r : partners[static_cast<size_t>(h)])
          if (q != r && group[static_cast<size_t>(q)] == group[static_cast<size_t>(r)] && tubes.count(tube_key(q, r)))
            return true;
      return false;
    };
    for (int pass = 0; pass < 2; ++pass) {
      for (auto& [g, mem] : members) {
        if (mem.size() < 3 || (max_members > 0 && static_cast<int>(mem.size()) > max_members)) continue;
        std::vector<size_t> in_group;
        for (size_t k = 0; k < evidence.size(); ++k)
          if (!removed[k] && evidence[k].panel_a != evidence[k].panel_b && group[static_cast<size_t>(evidence[k].panel_a)] == g &&
              group[static_cast<size_t>(evidence[k].panel_b)] == g)
            in_group.push_back(k);
        std::vector<bool> link(in_group.size());
        std::map<int, bool> has_link;
        for (size_t m = 0; m < in_group.size(); ++m) {
          const PairEvidence& e = evidence[in_group[m]];
          link[m] = linked(e.panel_a, e.panel_b, pass > 0);
          if (link[m]) has_link[e.panel_a] = has_link[e.panel_b] = true;
        }
        if (has_link.empty()) continue;  // undecided: a later pass, with tubes
        for (size_t m = 0; m < in_group.size(); ++m) {
          const PairEvidence& e = evidence[in_group[m]];
          if (link[m]) {
            tubes.insert(tube_key(e.panel_a, e.panel_b));
          } else if (has_link[e.panel_a] || has_link[e.panel_b]) {
            removed[in_group[m]] = true;
            ++count;
          }
        }
      }
    }
    // Stage 1 spreads a copy's one tube partner over all its copies. A tube whose two copies each
    // have one clearly strongest partner outside the group (by 0.05), these two partners linked
    // as above, and neither copy in another such tube, takes the probability that its copy has
    // any partner among its copies, 1 − Π(1 − p).
    if (raise_tubes) {
      std::vector<int> best(static_cast<size_t>(n), -1);
      std::vector<double> top(static_cast<size_t>(n), 0.0), second(static_cast<size_t>(n), 0.0);
      for (size_t k = 0; k < evidence.size(); ++k) {
        const PairEvidence& e = evidence[k];
        if (removed[k] || e.panel_a == e.panel_b) continue;
        if (group[static_cast<size_t>(e.panel_a)] == group[static_cast<size_t>(e.panel_b)]) continue;
        for (auto [c, q] : {std::make_pair(e.panel_a, e.panel_b), std::make_pair(e.panel_b, e.panel_a)}) {
          const size_t ci = static_cast<size_t>(c);
          if (e.pair_probability > top[ci]) {
            second[ci] = top[ci];
            top[ci] = e.pair_probability;
            best[ci] = q;
          } else {
            second[ci] = std::max(second[ci], e.pair_probability);
          }
        }
      }
      auto clear_best = [&](int c) {
        const size_t ci = static_cast<size_t>(c);
        return best[ci] >= 0 && top[ci] - second[ci] >= 0.05 ? best[ci] : -1;
      };
      std::vector<size_t> raise;
      std::map<int, int> times;
      for (size_t k = 0; k < evidence.size(); ++k) {
        const PairEvidence& e = evidence[k];
        if (removed[k] || e.panel_a == e.panel_b || group[static_cast<size_t>(e.panel_a)] != group[static_cast<size_t>(e.panel_b)])
          continue;
        if (!tubes.count(tube_key(e.panel_a, e.panel_b))) continue;
        // GarmentCode draws a tube's back half mirrored: its two halves' loops run opposite ways.
        if (clockwise.size() == static_cast<size_t>(n) &&
            clockwise[static_cast<size_t>(e.panel_a)] == clockwise[static_cast<size_t>(e.panel_b)])
          continue;
        const int q = clear_best(e.panel_a), r = clear_best(e.panel_b);
        const bool by_best = q >= 0 && r >= 0 &&
                             (q == r || connectivity[static_cast<size_t>(q)][static_cast<size_t>(r)] >= link_probability ||
                              tubes.count(tube_key(q, r)));
        // … or sewn to a tube of copies kept above (cuff skirts on a cuff's two halves).
        if (!by_best && !(chained_tubes && on_tube(e.panel_a, e.panel_b))) continue;
        raise.push_back(k);
        ++times[e.panel_a];
        ++times[e.panel_b];
      }
      std::set<int> decided;
      for (size_t k : raise) {
        PairEvidence& e = evidence[k];
        if (times[e.panel_a] != 1 || times[e.panel_b] != 1) continue;
        double none = 1.0;
        for (int c : members[group[static_cast<size_t>(e.panel_a)]])
          if (c != e.panel_a) none *= 1.0 - connectivity[static_cast<size_t>(e.panel_a)][static_cast<size_t>(c)];
        e.pair_probability = std::max(e.pair_probability, 1.0 - none);
        decided.insert(e.panel_a);
        decided.insert(e.panel_b);
      }
      // The decided copies' other in-group pairs read the same maps: they would take the tube's
      // samples from it.
      std::set<size_t> raised(raise.begin(), raise.end());
      for (size_t k = 0; k < evidence.size(); ++k) {
        const PairEvidence& e = evidence[k];
        if (removed[k] || raised.count(k) || e.panel_a == e.panel_b ||
            group[static_cast<size_t>(e.panel_a)] != group[static_cast<size_t>(e.panel_b)])
          continue;
        if (decided.count(e.panel_a) || decided.count(e.panel_b)) {
          removed[k] = true;
          ++count;
        }
      }
    }
  }
  std::vector<PairEvidence> kept;
  for (size_t k = 0; k < evidence.size(); ++k)
    if (!removed[k]) kept.push_back(std::move(evidence[k]));
  evidence = std::move(kept);
  return count;
}

std::vector<std::vector<double>> edge_lengths(const std::vector<std::vector<double>>& corners,
                                              const std::vector<double>& loop_length) {
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < corners.size(); ++i) {
    std::vector<double> c = corners[i], lengths;
    std::sort(c.begin(), c.end());
    for (size_t k = 0; k < c.size(); ++k) lengths.push_back((k + 1 < c.size() ? c[k + 1] : c[0] + loop_length[i]) - c[k]);
    out.push_back(std::move(lengths));
  }
  return out;
}

TwinSources add_twin_candidates(std::vector<std::vector<double>>& pair_p, double threshold,
                                const std::vector<double>& perimeter_cm, const std::vector<double>& area_cm2,
                                const std::vector<bool>& clockwise, const std::vector<int>& labels, double tolerance) {
  const int n = static_cast<int>(pair_p.size());
  SEAMNET_CHECK(perimeter_cm.size() == pair_p.size() && area_cm2.size() == pair_p.size() &&
                    clockwise.size() == pair_p.size() && labels.size() == pair_p.size(),
                "add_twin_candidates: per-panel inputs of different sizes");
  auto near = [tolerance](double x, double y) { return std::abs(x - y) <= tolerance * std::max(std::abs(x), std::abs(y)); };
  // Twins are two skirt panels (front or back) or two waistband panels by stage 1's labels: it
  // reads torsos, trousers and sleeve halves by their cut, and twin pairs of those only cost
  // stage-2 time. 0: neither.
  auto kind = [&](int x) {
    const int label = labels[static_cast<size_t>(x)];
    if (label == static_cast<int>(PanelLabel::kWaistband)) return 1;
    if (label == static_cast<int>(PanelLabel::kFrontSkirt) || label == static_cast<int>(PanelLabel::kBackSkirt)) return 2;
    return 0;
  };
  std::vector<std::vector<int>> twins_of(static_cast<size_t>(n));
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      if (x != y && kind(x) != 0 && kind(x) == kind(y) &&
          clockwise[static_cast<size_t>(x)] != clockwise[static_cast<size_t>(y)] &&
          near(perimeter_cm[static_cast<size_t>(x)], perimeter_cm[static_cast<size_t>(y)]) &&
          near(area_cm2[static_cast<size_t>(x)], area_cm2[static_cast<size_t>(y)]))
        twins_of[static_cast<size_t>(x)].push_back(y);
  auto is_twin = [&](int x, int y) {
    const auto& t = twins_of[static_cast<size_t>(x)];
    return std::find(t.begin(), t.end(), y) != t.end();
  };
  const std::vector<std::vector<double>> before = pair_p;
  TwinSources sources;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      // Not a front–back pair of one kind of piece (a sleeve's halves): its twins are its own.
      if (a == b || before[a][b] < threshold || is_twin(a, b)) continue;
      for (int t : twins_of[static_cast<size_t>(b)]) {
        if (t == a || is_twin(a, t) || before[a][t] >= threshold) continue;
        pair_p[a][t] = std::max(pair_p[a][t], before[a][b]);
        pair_p[t][a] = std::max(pair_p[t][a], before[a][b]);
        auto& src = sources[{std::min(a, t), std::max(a, t)}];
        const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
        if (std::find(src.begin(), src.end(), key) == src.end()) src.push_back(key);
      }
    }
  return sources;
}

std::vector<int> twin_exchanges(const TwinSources& sources, int n) {
  std::vector<int> partner(static_cast<size_t>(n), -1);
  for (const auto& [made, from] : sources)
    for (const auto& src : from) {
      // made = {a, t}, src = {a, b}: the panel they share is a.
      const int a = made.first == src.first || made.first == src.second ? made.first : made.second;
      const int t = made.first == a ? made.second : made.first;
      const int b = src.first == a ? src.second : src.first;
      if (t < 0 || b < 0 || t >= n || b >= n || t == b) continue;
      if (partner[static_cast<size_t>(t)] < 0 && partner[static_cast<size_t>(b)] < 0) {
        partner[static_cast<size_t>(t)] = b;
        partner[static_cast<size_t>(b)] = t;
      }
    }
  return partner;
}

int take_twin_places(std::vector<PairEvidence>& evidence, std::vector<PairEvidence> added, const TwinSources& sources,
                     const std::function<void(std::vector<PairEvidence>&)>& resolve) {
  int count = 0;
  for (PairEvidence& t : added) {
    const auto found = sources.find({t.panel_a, t.panel_b});
    if (found == sources.end()) continue;
    for (const auto& src : found->second) {
      const auto it = std::find_if(evidence.begin(), evidence.end(), [&](const PairEvidence& e) {
        return e.panel_a == src.first && e.panel_b == src.second;
      });
      if (it == evidence.end()) continue;
      // Only a claim about as strong as the pair's own can take its place.
      const int shared = it->panel_a == t.panel_a || it->panel_a == t.panel_b ? it->panel_a : it->panel_b;
      auto on = [shared](const PairEvidence& e) {
        size_t c = 0;
        for (float v : (e.panel_a == shared ? e.a : e.b).prob) c += v >= 0.5f;
        return c;
      };
      if (2 * on(t) < on(*it)) continue;
      std::vector<PairEvidence> duel = {*it, t};
      resolve(duel);
      if (duel.size() == 1 && duel[0].panel_a == t.panel_a && duel[0].panel_b == t.panel_b) {
        *it = std::move(t);
        ++count;
        break;
      }
      // Both left, one with the other's stretch cleared (TwinOptions::keep_remainder): the loser
      // keeps the rest of its claim, beside the winner.
      auto changed = [](const PairEvidence& x, const PairEvidence& y) { return x.a.prob != y.a.prob || x.b.prob != y.b.prob; };
      if (duel.size() == 2 && (changed(duel[0], *it) || changed(duel[1], t))) {
        *it = std::move(duel[0]);
        evidence.push_back(std::move(duel[1]));
        ++count;
        break;
      }
    }
  }
  return count;
}

int believe_collars_by_edge_length(std::vector<PairEvidence>& evidence, const std::vector<int>& labels,
                                   const std::vector<std::vector<double>>& edge_lengths, double probability,
                                   double min_cm, double tolerance_cm) {
  const int collar = static_cast<int>(PanelLabel::kCollar);
  int raised = 0;
  for (PairEvidence& e : evidence) {
    if (e.panel_a == e.panel_b) continue;
    const int la = labels.at(static_cast<size_t>(e.panel_a)), lb = labels.at(static_cast<size_t>(e.panel_b));
    if (!((la == collar && is_bodice(lb)) || (lb == collar && is_bodice(la)))) continue;
    bool match = false;
    for (double x : edge_lengths.at(static_cast<size_t>(e.panel_a)))
      for (double y : edge_lengths.at(static_cast<size_t>(e.panel_b)))
        match = match || (x >= min_cm && y >= min_cm && std::abs(x - y) <= tolerance_cm);
    if (match && e.pair_probability < probability) {
      e.pair_probability = probability;
      ++raised;
    }
  }
  return raised;
}

void PredictorOptions::use_models(const std::string& dir) {
  const std::filesystem::path d(dir);
  topology_model = (d / "topology.pt").string();
  seam_model = (d / "seam.pt").string();
  matcher_model = std::filesystem::exists(d / "matcher.json") ? (d / "matcher.json").string() : std::string();
}

Predictor::Predictor(const PredictorOptions& options) : options_(options) {
  for (const std::string& f : {options.topology_model, options.seam_model})
    SEAMNET_CHECK(std::filesystem::exists(f), f << ": model file not found (see models/MODEL_CARD.md, or pass --models DIR)");
  std::string meta;
  topology_ = nn::load_topology_net(options.topology_model, &meta);
  topology_->eval();
  topology_input_ = input_options_from_json(meta);
  const json m = json::parse(meta);
  threshold_ = options.connectivity_threshold >= 0 ? options.connectivity_threshold
                                                   : m.value("connectivity_threshold", 0.5);
  seam_ = nn::load_seam_net(options.seam_model, &meta);
  seam_->eval();
  seam_input_ = input_options_from_json(meta);
  if (!options.matcher_model.empty())
    options_.reconstruct.matcher = std::make_shared<ClusterMatcher>(load_cluster_matcher(options.matcher_model));
  for (auto* o : {&topology_input_, &seam_input_})
    if (options.resample_cm > 0) o->canon.resample_spacing_cm = options.resample_cm;
}

std::string Predictor::description() const {
  std::string d = std::filesystem::path(options_.topology_model).filename().string() + " + " +
                  std::filesystem::path(options_.seam_model).filename().string();
  if (!options_.matcher_model.empty()) d += " + " + std::filesystem::path(options_.matcher_model).filename().string();
  return d;
}

double grain_turn(const Pattern& pattern) {
  double c2 = 0, s2 = 0;  // Σ length · (cos 2φ, sin 2φ): directions, not vectors (φ and φ + 180° agree)
  for (const Panel& p : pattern.panels) {
    if (p.marks.grain_line.size() < 2) continue;
    const Vec2 d = p.marks.grain_line.back() - p.marks.grain_line.front();
    const double len = d.norm();
    if (len < 0.1) continue;
    const double phi = std::atan2(d.y(), d.x());
    c2 += len * std::cos(2 * phi);
    s2 += len * std::sin(2 * phi);
  }
  if (c2 == 0 && s2 == 0) return std::numeric_limits<double>::quiet_NaN();
  const double phi_deg = 0.5 * std::atan2(s2, c2) * 180.0 / M_PI;  // [−90, 90]
  double t = 90.0 - phi_deg;                                      // [0, 180]
  if (t > 90.0) t -= 180.0;                                        // (−90, 90]
  return t;
}

namespace {

// Greedily by confidence, the seams the stitch writer accepts (two seams may still share an edge
// after vertex snapping); what is dropped goes to `warnings`.
std::vector<Seam> writable_seams(const Pattern& pattern, std::vector<Seam> seams, std::vector<std::string>& warnings) {
  try {
    apply_seams(pattern, seams);
    return seams;
  } catch (const Error&) {
  }
  std::stable_sort(seams.begin(), seams.end(), [](const Seam& x, const Seam& y) { return x.confidence > y.confidence; });
  std::vector<Seam> kept;
  for (const Seam& s : seams) {
    kept.push_back(s);
    try {
      apply_seams(pattern, kept);
    } catch (const Error&) {
      kept.pop_back();
      warnings.push_back("dropped a seam between panels '" + pattern.panels[s.panel_a].name + "' and '" +
                         pattern.panels[s.panel_b].name + "' that shared an edge with a more confident one");
    }
  }
  return kept;
}

bool is_skirt(int label) {
  return label == static_cast<int>(PanelLabel::kFrontSkirt) || label == static_cast<int>(PanelLabel::kBackSkirt);
}

bool label_in(int label, std::initializer_list<PanelLabel> labels) {
  for (PanelLabel l : labels)
    if (label == static_cast<int>(l)) return true;
  return false;
}

// The pieces whose drawing convention GarmentCode fixes (fronts as seen from outside, backs
// mirrored), and those sewn to them the same way (convention_by_labels).
bool is_front_piece(int l) {
  return label_in(l, {PanelLabel::kFrontBodice, PanelLabel::kLeftFrontPants, PanelLabel::kRightFrontPants});
}
bool is_back_piece(int l) {
  return label_in(l, {PanelLabel::kBackBodice, PanelLabel::kLeftBackPants, PanelLabel::kRightBackPants});
}
bool is_trouser_piece(int l) {
  return label_in(l, {PanelLabel::kLeftFrontPants, PanelLabel::kRightFrontPants, PanelLabel::kLeftBackPants,
                      PanelLabel::kRightBackPants});
}
bool is_follower_piece(int l) {
  return label_in(l, {PanelLabel::kLeftSleeve, PanelLabel::kRightSleeve, PanelLabel::kCollar, PanelLabel::kWaistband});
}

}  // namespace

double label_pair_plausibility(const std::vector<float>& pa, const std::vector<float>& pb) {
  using L = PanelLabel;
  // The label pairs sewn together in the training split (40 of 78; docs/RESULTS.md "Session 15").
  static const std::vector<std::pair<L, L>> kSewn = {
      {L::kBackBodice, L::kFrontSkirt}, {L::kFrontBodice, L::kBackSkirt}, {L::kBackBodice, L::kLeftBackPants},
      {L::kBackBodice, L::kRightBackPants}, {L::kFrontBodice, L::kLeftFrontPants}, {L::kFrontBodice, L::kRightFrontPants},
      {L::kWaistband, L::kLeftBackPants}, {L::kWaistband, L::kRightBackPants}, {L::kWaistband, L::kLeftFrontPants},
      {L::kWaistband, L::kRightFrontPants}, {L::kLeftFrontPants, L::kLeftFrontPants},
      {L::kRightFrontPants, L::kRightFrontPants}, {L::kLeftFrontPants, L::kRightFrontPants},
      {L::kLeftBackPants, L::kRightBackPants}, {L::kCollar, L::kCollar}, {L::kCollar, L::kBackBodice},
      {L::kLeftBackPants, L::kLeftBackPants}, {L::kRightBackPants, L::kRightBackPants}, {L::kBackBodice, L::kBackSkirt},
      {L::kWaistband, L::kWaistband}, {L::kRightSleeve, L::kBackBodice}, {L::kLeftSleeve, L::kBackBodice},
      {L::kRightSleeve, L::kFrontBodice}, {L::kLeftSleeve, L::kFrontBodice}, {L::kFrontBodice, L::kFrontSkirt},
      {L::kCollar, L::kFrontBodice}, {L::kWaistband, L::kBackSkirt}, {L::kWaistband, L::kFrontSkirt},
      {L::kWaistband, L::kBackBodice}, {L::kFrontSkirt, L::kFrontSkirt}, {L::kRightFrontPants, L::kRightBackPants},
      {L::kLeftFrontPants, L::kLeftBackPants}, {L::kWaistband, L::kFrontBodice}, {L::kBackSkirt, L::kBackSkirt},
      {L::kRightSleeve, L::kRightSleeve}, {L::kLeftSleeve, L::kLeftSleeve}, {L::kFrontBodice, L::kFrontBodice},
      {L::kBackBodice, L::kBackBodice}, {L::kFrontBodice, L::kBackBodice}, {L::kFrontSkirt, L::kBackSkirt}};
  static const std::array<std::array<bool, kNumLabels>, kNumLabels> sewn = [] {
    std::array<std::array<bool, kNumLabels>, kNumLabels> m{};
    for (const auto& [x, y] : kSewn) m[static_cast<size_t>(x)][static_cast<size_t>(y)] = m[static_cast<size_t>(y)][static_cast<size_t>(x)] = true;
    return m;
  }();
  double p = 0;
  for (size_t x = 0; x < pa.size() && x < kNumLabels; ++x)
    for (size_t y = 0; y < pb.size() && y < kNumLabels; ++y)
      if (sewn[x][y]) p += static_cast<double>(pa[x]) * pb[y];
  return p;
}

namespace {

/// Per panel: stage 1 reads it as a sleeve, so it lies off the body's midline even when it is
/// symmetric (a file may give one sleeve piece for both arms).
std::vector<bool> sleeves(const std::vector<int>& labels) {
  std::vector<bool> out;
  for (int l : labels)
    out.push_back(l == static_cast<int>(PanelLabel::kLeftSleeve) || l == static_cast<int>(PanelLabel::kRightSleeve));
  return out;
}

/// Per panel: true when no seam touches it.
std::vector<bool> unsewn_panels(const std::vector<Seam>& seams, size_t n) {
  std::vector<bool> unsewn(n, true);
  for (const Seam& s : seams) {
    if (s.panel_a >= 0 && static_cast<size_t>(s.panel_a) < n) unsewn[static_cast<size_t>(s.panel_a)] = false;
    if (s.panel_b >= 0 && static_cast<size_t>(s.panel_b) < n) unsewn[static_cast<size_t>(s.panel_b)] = false;
  }
  return unsewn;
}

/// Per panel the group the seams put it in (a panel without seams is a group of its own), as the
/// index of one of the group's panels.
std::vector<size_t> seam_group_of(const std::vector<Seam>& seams, size_t n) {
  std::vector<size_t> root(n);
  for (size_t i = 0; i < n; ++i) root[i] = i;
  auto find = [&](size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const Seam& s : seams)
    if (s.panel_a >= 0 && s.panel_b >= 0 && static_cast<size_t>(s.panel_a) < n && static_cast<size_t>(s.panel_b) < n)
      root[find(static_cast<size_t>(s.panel_a))] = find(static_cast<size_t>(s.panel_b));
  for (size_t i = 0; i < n; ++i) root[i] = find(i);
  return root;
}

/// How many groups the seams join the n panels into.
int seam_groups(const std::vector<Seam>& seams, size_t n) {
  const std::vector<size_t> group = seam_group_of(seams, n);
  int count = 0;
  for (size_t i = 0; i < n; ++i) count += group[i] == i;
  return count;
}

}  // namespace

std::vector<std::pair<int, int>> joining_pairs(const Pattern& pattern, const std::vector<Seam>& seams,
                                               const RejoinOptions& o) {
  const size_t n = pattern.panels.size();
  // Groups, and the largest one by area (the garment's body).
  const std::vector<size_t> group = seam_group_of(seams, n);
  auto find = [&](size_t i) { return group[i]; };
  std::vector<double> group_area(n, 0.0);
  for (size_t i = 0; i < n; ++i) group_area[find(i)] += std::abs(pattern.panels[i].signed_area());
  const size_t body = static_cast<size_t>(std::max_element(group_area.begin(), group_area.end()) - group_area.begin());
  // Per panel the stretches no seam covers (on a grid of `step` cm), as lengths.
  const double step = 0.5;
  std::vector<std::vector<double>> free_runs(n);
  std::vector<double> perimeter(n);
  for (size_t i = 0; i < n; ++i) {
    const Boundary boundary(pattern.panels[i]);
    const double loop = perimeter[i] = boundary.length();
    const size_t cells = std::max<size_t>(1, static_cast<size_t>(std::ceil(loop / step)));
    std::vector<bool> sewn(cells, false), corner(cells, false);
    // Sharp corners end stretches: the edges of a panel no seam touches are stretches of their own.
    for (double at : corner_positions(pattern.panels[i], boundary, o.corner_turn_deg))
      corner[std::min(cells - 1, static_cast<size_t>(at / step))] = true;
    for (const Seam& s : seams)
      for (auto [panel, side] : {std::make_pair(s.panel_a, &s.a), std::make_pair(s.panel_b, &s.b)}) {
        if (panel != static_cast<int>(i)) continue;
        for (double t = 0; t < side->length_cm; t += step) {
          double at = std::fmod(side->start_cm + t, loop);
          if (at < 0) at += loop;
          sewn[std::min(cells - 1, static_cast<size_t>(at / step))] = true;
        }
      }
    size_t first = 0;  // a sewn cell or a corner
    while (first < cells && !sewn[first] && !corner[first]) ++first;
    if (first == cells) {
      free_runs[i].push_back(loop);
      continue;
    }
    size_t run = 0;
    for (size_t k = 1; k <= cells; ++k) {  // from just after `first`, once round
      const size_t c = (first + k) % cells;
      if (!sewn[c] && !corner[c]) {
        ++run;
        continue;
      }
      if (corner[c] && !sewn[c]) ++run;  // the corner's cell closes the stretch before it
      if (static_cast<double>(run) * step >= o.min_free_cm) free_runs[i].push_back(static_cast<double>(run) * step);
      run = 0;
    }
  }
  // Copies (and mirror twins): equal perimeters and areas.
  auto copies = [&](size_t i, size_t j) {
    const double ai = std::abs(pattern.panels[i].signed_area()), aj = std::abs(pattern.panels[j].signed_area());
    return std::abs(perimeter[i] - perimeter[j]) <= 1e-3 * std::max(perimeter[i], perimeter[j]) &&
           std::abs(ai - aj) <= 1e-3 * std::max(ai, aj);
  };
  std::vector<size_t> kind(n);
  for (size_t i = 0; i < n; ++i) {
    kind[i] = i;
    for (size_t j = 0; j < i; ++j)
      if (copies(i, j)) {
        kind[i] = kind[j];
        break;
      }
  }
  const double cloth = std::accumulate(group_area.begin(), group_area.end(), 0.0);
  if (std::getenv("SEAMNET_DEBUG_REJOIN"))
    for (size_t i = 0; i < n; ++i) {
      std::fprintf(stderr, "rejoin: panel %zu group %zu kind %zu free", i, find(i), kind[i]);
      for (double r : free_runs[i]) std::fprintf(stderr, " %.1f", r);
      if (find(i) == i && i != body) std::fprintf(stderr, " (group share %.3f)", group_area[i] / cloth);
      std::fprintf(stderr, "\n");
    }
  std::vector<std::pair<int, int>> out;
  for (size_t g = 0; g < n; ++g) {
    if (find(g) == body || free_runs[g].empty() || group_area[find(g)] > o.max_group_share * cloth) continue;
    std::map<size_t, double> closest;  // kind → |log length ratio| of its closest pair of stretches
    for (size_t m = 0; m < n; ++m) {
      if (find(m) == find(g) || kind[m] == kind[g]) continue;
      for (double rg : free_runs[g])
        for (double rm : free_runs[m]) {
          const double r = std::abs(std::log(rm / rg));
          if (r > std::log(o.max_length_ratio)) continue;
          auto it = closest.find(kind[m]);
          if (it == closest.end() || r < it->second) closest[kind[m]] = r;
        }
    }
    std::vector<std::pair<double, size_t>> kinds;
    for (auto [k, r] : closest) kinds.emplace_back(r, k);
    std::sort(kinds.begin(), kinds.end());
    if (static_cast<int>(kinds.size()) > o.max_kinds) kinds.resize(static_cast<size_t>(o.max_kinds));
    for (auto [r, k] : kinds)
      for (size_t m = 0; m < n; ++m) {
        if (kind[m] != k || find(m) == find(g)) continue;
        const std::pair<int, int> p(static_cast<int>(std::min(g, m)), static_cast<int>(std::max(g, m)));
        if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Prediction Predictor::predict(const Pattern& input, const OracleHints* oracle) const {
  Prediction best = predict_at_scale(input, oracle);
  if (oracle != nullptr || input.panels.size() < 2) return best;
  auto unsewn_count = [&](const Prediction& p) {
    const std::vector<bool> u = unsewn_panels(p.seams, input.panels.size());
    return std::count(u.begin(), u.end(), true);
  };
  auto fewest = unsewn_count(best);
  double s1 = best.seconds_stage1, s2 = best.seconds_stage2, s3 = best.seconds_reconstruct;
  for (double k : options_.rescale_factors) {
    if (fewest == 0) break;
    if (!(k > 0) || k == 1.0) continue;
    Prediction p = predict_at_scale(scaled(input, k), nullptr);
    s1 += p.seconds_stage1;
    s2 += p.seconds_stage2;
    s3 += p.seconds_reconstruct;
    for (Seam& s : p.seams) {
      s.a = {s.a.start_cm / k, s.a.length_cm / k};
      s.b = {s.b.start_cm / k, s.b.length_cm / k};
    }
    const auto u = unsewn_count(p);
    if (u < fewest) {
      fewest = u;
      p.scale = k;
      best = std::move(p);
    }
  }
  // A garment is one piece of cloth: where the seams leave panels in more than one group, the
  // pattern is read again with the pairs that could join the groups made candidates, and that
  // reading is kept when it joins groups (fewer groups; on a tie, fewer panels unsewn).
  if (options_.rejoin_groups && forced_pairs_.empty()) {
    const size_t n = input.panels.size();
    const int parts = seam_groups(best.seams, n);
    if (parts > 1) {
      Predictor with(*this);
      with.forced_pairs_ = joining_pairs(input, best.seams, options_.rejoin);
      with.forced_panel_count_ = n;
      // Many pairs: many panels apart (the gores of a skirt stage 1 did not link), not a cuff or
      // a collar; reading them all again would cost more than it could mend.
      if (static_cast<int>(with.forced_pairs_.size()) > options_.rejoin.max_pairs) with.forced_pairs_.clear();
      if (!with.forced_pairs_.empty()) {
        Prediction p = with.predict(input, nullptr);
        s1 += p.seconds_stage1;
        s2 += p.seconds_stage2;
        s3 += p.seconds_reconstruct;
        const int again = seam_groups(p.seams, n);
        if (std::getenv("SEAMNET_DEBUG_REJOIN")) {
          std::fprintf(stderr, "rejoin: %d groups -> %d, unsewn %ld -> %ld, pairs", parts, again,
                       static_cast<long>(unsewn_count(best)), static_cast<long>(unsewn_count(p)));
          for (auto [a, b] : with.forced_pairs_) std::fprintf(stderr, " %d-%d", a, b);
          std::fprintf(stderr, "\n");
        }
        if (again < parts || (again == parts && unsewn_count(p) < unsewn_count(best))) {
          p.rejoined = true;
          best = std::move(p);
        }
      }
    }
  }
  best.seconds_stage1 = s1;
  best.seconds_stage2 = s2;
  best.seconds_reconstruct = s3;
  return best;
}

Prediction Predictor::predict_at_scale(const Pattern& input, const OracleHints* oracle) const {
  if (options_.orientation == Orientation::kGrain) {
    const double turn = grain_turn(input);
    if (std::isfinite(turn)) return predict_turned(input, turn);
  }
  if (options_.split_halves && options_.halves_without_grain && oracle == nullptr) return predict_turned(input, 0.0);
  if (options_.convention_by_labels && oracle == nullptr && !loops_follow_garmentcode(input)) {
    torch::NoGradGuard no_grad;
    const torch::Tensor probs =
        torch::softmax(stage1(raster::build_garment_input(input, topology_input_)).label_logits, 1);
    const bool by_loops = loops_tell_mirroring(input);
    const std::vector<int> flip = pieces_to_mirror(input, probs, 0.5, by_loops);
    Pattern normal = with_panels_mirrored(input, flip);
    normal.garmentcode_loops = false;  // its loops follow GarmentCode's convention only where we made them
    Prediction out = predict_as_given(normal, nullptr, /*redrawn=*/by_loops);
    std::vector<bool> mirrored;  // per panel, for input whose loops tell nothing
    if (!by_loops) {
      mirrored.assign(input.panels.size(), false);
      for (int i : flip) mirrored[static_cast<size_t>(i)] = true;
    }
    const std::vector<int> more = pieces_to_mirror_by_seams(normal, out.labels, out.seams, 5.0, mirrored);
    if (!more.empty()) {
      normal = with_panels_mirrored(normal, more);
      out = predict_as_given(normal, nullptr, /*redrawn=*/by_loops);
    }
    out.mirrored_panels = flip;
    out.mirrored_panels.insert(out.mirrored_panels.end(), more.begin(), more.end());
    std::sort(out.mirrored_panels.begin(), out.mirrored_panels.end());
    return out;
  }
  return predict_as_given(input, oracle);
}

std::vector<int> bodices_by_neckline(const Pattern& upright, const HalvedPattern& halved,
                                     const std::vector<int>& half_labels, double min_difference_cm) {
  const size_t n = upright.panels.size();
  const int front = static_cast<int>(PanelLabel::kFrontBodice), back = static_cast<int>(PanelLabel::kBackBodice);
  std::vector<std::vector<size_t>> halves_of(n);
  for (size_t i = 0; i < halved.origin.size(); ++i)
    if (halved.origin[i].is_half && !halved.origin[i].sleeve) halves_of[static_cast<size_t>(halved.origin[i].whole)].push_back(i);
  std::vector<std::pair<size_t, double>> torso;  // (piece, neckline depth)
  for (size_t w = 0; w < n; ++w) {
    if (halves_of[w].size() != 2) continue;
    bool bodice = true;
    for (size_t i : halves_of[w]) bodice = bodice && i < half_labels.size() && (half_labels[i] == front || half_labels[i] == back);
    if (!bodice) continue;
    // The halves start at the axis crossings; the upper one is the neckline's lowest point.
    const Boundary b(upright.panels[w]);
    const double crossing = std::max(b.point_at(halved.origin[halves_of[w][0]].from_cm).y(),
                                     b.point_at(halved.origin[halves_of[w][1]].from_cm).y());
    torso.emplace_back(w, upright.panels[w].bbox().second.y() - crossing);
  }
  std::vector<int> out(n, kUnknownLabel);
  if (torso.size() < 2) return out;
  double lo = torso[0].second, hi = lo;
  for (const auto& [w, d] : torso) {
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  if (hi - lo < min_difference_cm) return out;
  for (const auto& [w, d] : torso) out[w] = d > 0.5 * (lo + hi) ? front : back;
  return out;
}


Prediction Predictor::predict_turned(const Pattern& input, double turn_deg, const std::vector<bool>& keep_whole) const {
  const Pattern turned = rotated(input, turn_deg);
  torch::NoGradGuard no_grad;
  HalvedPattern halved;
  torch::Tensor half_probs;  // stage 1's label probabilities on halved.pattern
  auto read_halves = [&]() {
    half_probs = torch::softmax(stage1(raster::build_garment_input(halved.pattern, topology_input_)).label_logits, 1);
  };
  if (options_.split_halves) {
    HalvesOptions first = options_.halves;
    if (!keep_whole.empty()) first.keep_whole = keep_whole;
    halved = split_halves(turned, first);
    if (halved.split_count > 0) {
      // Stage 1 on the halves: pieces it reads as skirt panels stay whole.
      read_halves();
      const torch::Tensor top = std::get<1>(half_probs.max(1));
      HalvesOptions again = first;
      again.keep_whole.resize(input.panels.size(), false);
      bool any = false;
      for (size_t i = 0; i < halved.origin.size(); ++i)
        if (halved.origin[i].is_half && is_skirt(top[static_cast<int64_t>(i)].item<int>())) {
          again.keep_whole[static_cast<size_t>(halved.origin[i].whole)] = true;
          any = true;
        }
      if (any) {
        halved = split_halves(turned, again);
        if (halved.split_count > 0) read_halves();
      }
    }
  }
  if (halved.split_count == 0) {
    Prediction out = predict_as_given(turned, nullptr);
    out.turn_deg = turn_deg;
    if (options_.front_by_neckline && options_.split_halves) {
      // Whole bodices (read whole after their halves came out unsewn) are told apart by their
      // necklines too: the halves they would have been cut into give the depth.
      const HalvedPattern probe = split_halves(turned, options_.halves);
      std::vector<int> probe_labels;
      for (const HalfOrigin& o : probe.origin) probe_labels.push_back(out.labels[static_cast<size_t>(o.whole)]);
      const std::vector<int> forced = bodices_by_neckline(turned, probe, probe_labels);
      for (size_t w = 0; w < forced.size(); ++w)
        if (forced[w] != kUnknownLabel) out.labels[w] = forced[w];
    }
    return out;
  }
  // Fronts and backs by their necklines.
  const size_t n = input.panels.size();
  std::vector<int> out_mirrored;
  OracleHints hints;
  std::vector<int> forced(n, kUnknownLabel);
  std::vector<double> forced_confidence(n, 0.0);
  if (options_.front_by_neckline) {
    const torch::Tensor& probs = half_probs;
    const torch::Tensor top = std::get<1>(probs.max(1)).contiguous();
    const std::vector<int> half_labels(top.data_ptr<int64_t>(), top.data_ptr<int64_t>() + top.numel());
    forced = bodices_by_neckline(turned, halved, half_labels);
    const int front = static_cast<int>(PanelLabel::kFrontBodice), back = static_cast<int>(PanelLabel::kBackBodice);
    for (size_t i = 0; i < halved.origin.size(); ++i) {
      const size_t w = static_cast<size_t>(halved.origin[i].whole);
      if (forced[w] == kUnknownLabel) continue;
      if (hints.labels.empty()) hints.labels.assign(halved.origin.size(), -1);
      hints.labels[i] = forced[w];
      const auto row = probs[static_cast<int64_t>(i)];
      forced_confidence[w] = std::max(forced_confidence[w], (row[front] + row[back]).item<double>());
    }
  }
  // A bodice's two halves meet only along its fold: stage 2 must not sew one half's side seam to
  // the other's (a back sewn to itself instead of to the front).
  for (size_t i = 0; i < halved.origin.size(); ++i)
    for (size_t j = i + 1; j < halved.origin.size(); ++j)
      if (halved.origin[i].is_half && halved.origin[i].whole == halved.origin[j].whole &&
          is_bodice(forced[static_cast<size_t>(halved.origin[i].whole)]))
        hints.excluded_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  const bool any_hint = !hints.labels.empty() || !hints.excluded_pairs.empty();
  // CAD draws every piece as seen from outside; GarmentCode draws backs mirrored. With
  // convention_by_labels the halves of the backs are shown mirrored (positions on them unchanged).
  std::vector<int> back_halves;
  if (options_.convention_by_labels)
    for (size_t i = 0; i < halved.origin.size(); ++i)
      if (halved.origin[i].is_half && !halved.origin[i].sleeve &&
          forced[static_cast<size_t>(halved.origin[i].whole)] == static_cast<int>(PanelLabel::kBackBodice)) {
        back_halves.push_back(static_cast<int>(i));
        out_mirrored.push_back(halved.origin[i].whole);
      }
  const Prediction h = predict_as_given(with_panels_mirrored(halved.pattern, back_halves), any_hint ? &hints : nullptr);
  // Back on the input's panels: a piece takes the label of its surer half, a pair the highest
  // probability of its halves' pairs.
  Prediction out;
  out.connectivity_threshold = h.connectivity_threshold;
  out.turn_deg = turn_deg;
  out.halved_pieces = halved.split_count;
  out.halved_sleeves = halved.sleeve_count;
  std::sort(out_mirrored.begin(), out_mirrored.end());
  out_mirrored.erase(std::unique(out_mirrored.begin(), out_mirrored.end()), out_mirrored.end());
  out.mirrored_panels = out_mirrored;
  out.labels.assign(n, kUnknownLabel);
  out.label_confidence.assign(n, -1.0);
  out.connectivity.assign(n, std::vector<double>(n, 0.0));
  for (size_t i = 0; i < halved.origin.size(); ++i) {
    const size_t w = static_cast<size_t>(halved.origin[i].whole);
    if (h.label_confidence[i] > out.label_confidence[w]) {
      out.label_confidence[w] = h.label_confidence[i];
      out.labels[w] = h.labels[i];
    }
    for (size_t j = 0; j < halved.origin.size(); ++j) {
      const size_t v = static_cast<size_t>(halved.origin[j].whole);
      if (v != w) out.connectivity[w][v] = std::max(out.connectivity[w][v], h.connectivity[i][j]);
    }
  }
  for (size_t w = 0; w < n; ++w)
    if (forced[w] != kUnknownLabel) {
      out.labels[w] = forced[w];
      out.label_confidence[w] = forced_confidence[w];
    }
  for (const auto& [a, b] : h.candidate_pairs) {
    const std::pair<int, int> p(halved.origin[static_cast<size_t>(a)].whole, halved.origin[static_cast<size_t>(b)].whole);
    if (std::find(out.candidate_pairs.begin(), out.candidate_pairs.end(), p) == out.candidate_pairs.end())
      out.candidate_pairs.push_back(p);
  }
  for (const std::string& w : h.warnings) out.warnings.push_back(on_wholes(w, halved, input));
  std::vector<Seam> wholes = seams_on_wholes(halved, input, h.seams);
  // Positions on the turned pattern are positions on the input (a turn keeps arc length).
  const std::vector<Boundary> boundaries = make_boundaries(turned);
  if (options_.mirror_seams &&
      complete_by_symmetry(wholes, boundaries, mirror_images(turned, boundaries, sleeves(out.labels), options_.symmetry),
                           options_.symmetry) > 0)
    classify_seams(wholes, turned, boundaries);
  if (options_.junction_directions) orient_by_junctions(wholes, boundaries, options_.directions, collars(out.labels));
  out.seams = writable_seams(input, std::move(wholes), out.warnings);
  out.seconds_stage1 = h.seconds_stage1;
  out.seconds_stage2 = h.seconds_stage2;
  out.seconds_reconstruct = h.seconds_reconstruct;
  if (options_.unsewn_halves_whole && keep_whole.empty()) {
    const std::vector<bool> unsewn = unsewn_panels(out.seams, n);
    std::vector<bool> whole(n, false);
    bool any = false;
    for (const HalfOrigin& o : halved.origin)
      if (o.is_half && unsewn[static_cast<size_t>(o.whole)]) any = whole[static_cast<size_t>(o.whole)] = true;
    if (any) {
      Prediction again = predict_turned(input, turn_deg, whole);
      const std::vector<bool> still = unsewn_panels(again.seams, n);
      if (std::count(still.begin(), still.end(), true) < std::count(unsewn.begin(), unsewn.end(), true)) {
        again.seconds_stage1 += out.seconds_stage1;
        again.seconds_stage2 += out.seconds_stage2;
        again.seconds_reconstruct += out.seconds_reconstruct;
        return again;
      }
    }
  }
  return out;
}

nn::TopologyOutput Predictor::stage1(const raster::GarmentInput& in1) const {
  const int64_t n = in1.panel_count();
  auto [images1, desc1] = panel_tensors(in1, raster::kStage1Channels.data(),
                                        static_cast<int>(raster::kStage1Channels.size()), topology_input_.raster);
  torch::Tensor pairs1 = torch::empty({n, n, features::kNumPairFeatures});
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j) {
      const auto& f = in1.pair(static_cast<int>(i), static_cast<int>(j));
      const float v[4] = {f.cos_theta, f.sin_theta, f.consistency, f.similarity};
      std::copy(v, v + 4, pairs1.data_ptr<float>() + (i * n + j) * 4);
    }
  return topology_->forward(images1, desc1, pairs1);
}

torch::Tensor front_back_by_loop_direction(const torch::Tensor& probs, const Pattern& pattern) {
  SEAMNET_CHECK(probs.dim() == 2 && probs.size(0) == static_cast<int64_t>(pattern.panels.size()) &&
                    probs.size(1) == kNumLabels,
                "front_back_by_loop_direction: " << probs.sizes() << " for " << pattern.panels.size() << " panels");
  using L = PanelLabel;
  static const std::array<std::pair<L, L>, 3> kPairs{{{L::kFrontBodice, L::kBackBodice},
                                                      {L::kLeftFrontPants, L::kLeftBackPants},
                                                      {L::kRightFrontPants, L::kRightBackPants}}};
  torch::Tensor out = probs.clone();
  for (int64_t i = 0; i < out.size(0); ++i) {
    const bool cw = pattern.panels[static_cast<size_t>(i)].signed_area() < 0;
    for (const auto& [front, back] : kPairs) {
      const int64_t to = static_cast<int64_t>(cw ? back : front), from = static_cast<int64_t>(cw ? front : back);
      out[i][to] += out[i][from];
      out[i][from] = 0.0f;
    }
  }
  return out;
}

bool loops_follow_garmentcode(const Pattern& pattern) {
  if (!pattern.garmentcode_loops) return false;
  bool cw = false, ccw = false;
  for (const Panel& panel : pattern.panels) (panel.signed_area() < 0 ? cw : ccw) = true;
  return cw && ccw;
}

bool loops_tell_mirroring(const Pattern& pattern) { return !from_cad_or_svg(pattern); }

std::vector<int> pieces_to_mirror(const Pattern& pattern, const torch::Tensor& label_probs, double min_probability,
                                  bool by_loops) {
  SEAMNET_CHECK(label_probs.dim() == 2 && label_probs.size(0) == static_cast<int64_t>(pattern.panels.size()) &&
                    label_probs.size(1) == kNumLabels,
                "pieces_to_mirror: " << label_probs.sizes() << " for " << pattern.panels.size() << " panels");
  const auto [p, top] = label_probs.max(1);
  const int64_t n = label_probs.size(0);
  std::vector<int> label(static_cast<size_t>(n), kUnknownLabel);  // stage 1's, where it is sure enough
  for (int64_t i = 0; i < n; ++i)
    if (p[i].item<double>() >= min_probability) label[static_cast<size_t>(i)] = static_cast<int>(top[i].item<int64_t>());
  // Trouser pieces: the back ones are the larger (the seat and the longer crotch extension; every
  // back is ≥ 13 % larger than its front over the pants of both corpora), stage 1 is not sure of it
  // on backs drawn unmirrored. Used when the pieces' areas split clearly (≥ 8 %).
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int64_t i = 0; i < n; ++i)
    if (is_trouser_piece(label[static_cast<size_t>(i)])) {
      const double a = std::fabs(pattern.panels[static_cast<size_t>(i)].signed_area());
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  const bool by_area = hi > 0 && hi >= 1.08 * lo;
  std::vector<int> out;
  for (int64_t i = 0; i < n; ++i) {
    const int l = label[static_cast<size_t>(i)];
    const Panel& panel = pattern.panels[static_cast<size_t>(i)];
    bool front = is_front_piece(l), back = is_back_piece(l);
    if (by_area && is_trouser_piece(l)) {
      back = std::fabs(panel.signed_area()) > 0.5 * (lo + hi);
      front = !back;
    }
    const bool cw = panel.signed_area() < 0;
    if (by_loops ? (front && cw) || (back && !cw) : back) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<int> pieces_to_mirror_by_seams(const Pattern& pattern, const std::vector<int>& labels,
                                           const std::vector<Seam>& seams, double min_seam_cm,
                                           const std::vector<bool>& mirrored) {
  const size_t n = pattern.panels.size();
  SEAMNET_CHECK(labels.size() == n, "pieces_to_mirror_by_seams: " << labels.size() << " labels for " << n << " panels");
  auto seed = [&](size_t i) { return is_front_piece(labels[i]) || is_back_piece(labels[i]); };
  auto follower = [&](size_t i) { return is_follower_piece(labels[i]); };
  std::vector<double> best(n, 0.0);
  std::vector<int> partner(n, -1);
  for (const Seam& s : seams) {
    if (s.panel_a < 0 || s.panel_b < 0 || s.panel_a == s.panel_b) continue;
    const auto a = static_cast<size_t>(s.panel_a), b = static_cast<size_t>(s.panel_b);
    if (a >= n || b >= n) continue;
    const double length = 0.5 * (s.a.length_cm + s.b.length_cm);
    for (auto [f, t] : {std::pair<size_t, size_t>{a, b}, {b, a}})
      if (follower(f) && seed(t) && length > best[f]) {
        best[f] = length;
        partner[f] = static_cast<int>(t);
      }
  }
  std::vector<int> out;
  for (size_t i = 0; i < n; ++i) {
    if (partner[i] < 0 || best[i] < min_seam_cm) continue;
    if (!mirrored.empty()) {
      if (mirrored.at(static_cast<size_t>(partner[i])) && !mirrored.at(i)) out.push_back(static_cast<int>(i));
      continue;
    }
    const bool cw = pattern.panels[i].signed_area() < 0;
    const bool want_cw = pattern.panels[static_cast<size_t>(partner[i])].signed_area() < 0;
    if (cw != want_cw) out.push_back(static_cast<int>(i));
  }
  return out;
}

namespace {
// Per panel, where the loops predict_loops_as_given sees start on the file's loops (canonical
// starts), so that debug_dump prints the file's positions; null: they are the file's.
thread_local const std::vector<double>* t_debug_offsets = nullptr;

// Sets t_debug_offsets for one scope.
struct DebugOffsetsScope {
  const std::vector<double>* outer = t_debug_offsets;
  explicit DebugOffsetsScope(const std::vector<double>* offsets) { t_debug_offsets = offsets; }
  ~DebugOffsetsScope() { t_debug_offsets = outer; }
};

// With SEAMNET_DEBUG_EVIDENCE set, prints every candidate pair's runs of samples at or above the map
// threshold (positions in cm along each stored loop of the file, mean map value; a run across the
// file's vertex 0 reads [a..b] with b < a) to stderr: a diagnosis aid.
void debug_dump(const char* stage, const std::vector<PairEvidence>& evidence, const Pattern& pattern, double thr) {
  if (!std::getenv("SEAMNET_DEBUG_EVIDENCE")) return;
  auto file_cm = [&](int panel, double s) {
    if (!t_debug_offsets) return s;
    const double off = t_debug_offsets->at(static_cast<size_t>(panel));
    return off == 0 ? s : Boundary(pattern.panels[static_cast<size_t>(panel)]).wrap(s + off);
  };
  auto runs = [&](const BoundaryEvidence& e, int panel) {
    std::string s;
    const size_t S = e.prob.size();
    for (size_t i = 0; i < S; ++i) {
      if (e.prob[i] < thr || (i > 0 && e.prob[i - 1] >= thr)) continue;
      size_t j = i;
      double sum = 0;
      while (j < S && e.prob[j] >= thr) sum += e.prob[j++];
      char buf[96];
      std::snprintf(buf, sizeof buf, " [%.1f..%.1f m%.2f]", file_cm(panel, e.position_cm[i]),
                    file_cm(panel, e.position_cm[j - 1]), sum / (j - i));
      s += buf;
    }
    return s;
  };
  std::fprintf(stderr, "== %s\n", stage);
  for (const PairEvidence& e : evidence) {
    std::fprintf(stderr, "%s - %s p%.3f\n   a:%s\n", pattern.panels[e.panel_a].name.c_str(),
                 pattern.panels[e.panel_b].name.c_str(), e.pair_probability, runs(e.a, e.panel_a).c_str());
    if (e.panel_a != e.panel_b) std::fprintf(stderr, "   b:%s\n", runs(e.b, e.panel_b).c_str());
  }
}

// With SEAMNET_DEBUG_SEAMS=1: the seams after a reconstruction step, on the loops as this pass
// reads them (canonical starts, turned or halved pieces: not the file's positions).
void debug_seams(const char* step, const std::vector<Seam>& seams, const Pattern& pattern) {
  if (!std::getenv("SEAMNET_DEBUG_SEAMS")) return;
  std::fprintf(stderr, "== seams after %s\n", step);
  for (const Seam& s : seams)
    std::fprintf(stderr, "  %s [%.2f +%.2f] %s %s [%.2f +%.2f]\n", pattern.panels[s.panel_a].name.c_str(), s.a.start_cm,
                 s.a.length_cm, s.reversed ? "<->" : "==>", pattern.panels[s.panel_b].name.c_str(), s.b.start_cm,
                 s.b.length_cm);
}

}  // namespace

Prediction Predictor::predict_as_given(const Pattern& input, const OracleHints* oracle, bool redrawn) const {
  if (!options_.canonical_starts) return predict_loops_as_given(input, oracle, redrawn);
  raster::CanonOptions canon = seam_input_.canon;
  canon.resample_spacing_cm = 0;
  std::vector<double> offset;
  const Pattern started = raster::with_canonical_starts(input, &offset, canon);
  Prediction out;
  {
    const DebugOffsetsScope debug(&offset);
    out = predict_loops_as_given(started, oracle, redrawn);
  }
  const std::vector<Boundary> loops = make_boundaries(input);
  for (Seam& s : out.seams)
    for (auto [panel, side] : {std::make_pair(s.panel_a, &s.a), std::make_pair(s.panel_b, &s.b)}) {
      const size_t i = static_cast<size_t>(panel);
      if (offset.at(i) != 0) side->start_cm = loops[i].wrap(side->start_cm + offset[i]);
    }
  return out;
}

Prediction Predictor::predict_loops_as_given(const Pattern& pattern, const OracleHints* oracle, bool redrawn) const {
  torch::NoGradGuard no_grad;
  Prediction out;
  out.connectivity_threshold = threshold_;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const Clock::time_point t_start = Clock::now();
  const raster::GarmentInput in1 = raster::build_garment_input(pattern, topology_input_);
  const raster::GarmentInput in2 =
      same_raster(topology_input_, seam_input_) ? in1 : raster::build_garment_input(pattern, seam_input_);
  const int64_t n = in1.panel_count();

  // Stage 1 (and on the mirror image, averaged, with mirror_average).
  const nn::TopologyOutput t = stage1(in1);
  torch::Tensor label_probs = torch::softmax(t.label_logits, 1);
  torch::Tensor conn = torch::sigmoid(t.conn_logits);
  raster::GarmentInput in2m;
  if (options_.mirror_average) {
    const Pattern mirror = mirrored(pattern);
    const raster::GarmentInput in1m = raster::build_garment_input(mirror, topology_input_);
    in2m = same_raster(topology_input_, seam_input_) ? in1m : raster::build_garment_input(mirror, seam_input_);
    const nn::TopologyOutput tm = stage1(in1m);
    label_probs = 0.5 * (label_probs + swap_left_right(torch::softmax(tm.label_logits, 1)));
    conn = 0.5 * (conn + torch::sigmoid(tm.conn_logits));
  }
  // GarmentCode's loop directions (fronts counter-clockwise, backs drawn mirrored) decide between
  // copies and twins that differ only in them, and between a front and a back label; not for DXF
  // or SVG input (their readers clear garmentcode_loops), nor for a file whose loops all run one way.
  const bool loops = loops_follow_garmentcode(pattern);
  if ((loops || redrawn) && options_.labels_by_loop_direction)
    label_probs = front_back_by_loop_direction(label_probs, pattern);
  out.connectivity.assign(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), 0.0));
  // Labels: interchangeable panels (identical inputs, e.g. the two cuffs) are decided together.
  const torch::Tensor lp = label_probs.contiguous();
  const int64_t num_labels = lp.size(1);
  std::vector<std::vector<float>> rows(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) rows[i].assign(lp.data_ptr<float>() + i * num_labels, lp.data_ptr<float>() + (i + 1) * num_labels);
  const std::vector<int> interchangeable = raster::interchangeable_panels(in1);
  out.labels = decode_labels(rows, interchangeable);
  for (int64_t i = 0; i < n; ++i) {
    out.label_confidence.push_back(rows[i][static_cast<size_t>(out.labels[i])]);
    for (int64_t j = 0; j < n; ++j) out.connectivity[i][j] = i == j ? 0.0 : conn[i][j].item<double>();
  }

  // Candidate graph. With max_partners, rank[a][b] = place of b among a's partners (0: most probable).
  std::vector<std::vector<int>> rank(static_cast<size_t>(n), std::vector<int>(static_cast<size_t>(n), 0));
  if (options_.max_partners > 0)
    for (int a = 0; a < n; ++a) {
      std::vector<int> order;
      for (int b = 0; b < n; ++b)
        if (b != a) order.push_back(b);
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return out.connectivity[a][x] > out.connectivity[a][y]; });
      for (size_t r = 0; r < order.size(); ++r) rank[a][order[r]] = static_cast<int>(r);
    }
  auto within_cap = [&](int a, int b) {
    return options_.max_partners <= 0 || rank[a][b] < options_.max_partners || rank[b][a] < options_.max_partners;
  };
  // With group_candidates: the chance that a connects to any copy of b (or b to any copy of a).
  std::vector<std::vector<double>> pair_p = out.connectivity;
  // Groups of copies that rings do not take (rings: ≥ ring_min_members).
  const int max_copies = options_.ring_interchangeable ? options_.ring_min_members - 1 : 0;
  if (options_.group_candidates) {
    std::map<int, std::vector<int>> copies;
    for (int i = 0; i < n; ++i) copies[interchangeable[static_cast<size_t>(i)]].push_back(i);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        if (a == b || interchangeable[static_cast<size_t>(a)] == interchangeable[static_cast<size_t>(b)]) continue;
        const auto& gb = copies[interchangeable[static_cast<size_t>(b)]];
        if (gb.size() < 2 || (max_copies > 0 && static_cast<int>(gb.size()) > max_copies)) continue;
        double none = 1.0;
        for (int g : gb) none *= 1.0 - out.connectivity[a][g];
        pair_p[a][b] = std::max(pair_p[a][b], 1.0 - none);
        pair_p[b][a] = std::max(pair_p[b][a], 1.0 - none);
      }
  }
  // With twin_candidates: which candidate pairs made each pair a candidate as their twin's.
  TwinSources twin_sources;
  if (options_.twin_candidates && loops) {
    const auto [perimeter, area] = perimeters_and_areas(in1);
    std::vector<bool> clockwise;
    for (const Panel& panel : pattern.panels) clockwise.push_back(panel.signed_area() < 0);
    twin_sources = add_twin_candidates(pair_p, threshold_, perimeter, area, clockwise, out.labels,
                                       options_.twins.loop_tolerance);
  }
  auto plausible = [&](int a, int b) {
    return options_.min_label_pair_plausibility <= 0 ||
           label_pair_plausibility(rows[static_cast<size_t>(a)], rows[static_cast<size_t>(b)]) >=
               options_.min_label_pair_plausibility;
  };
  // Pairs a reading that left the panels in groups asked for (joining_pairs), by the input's
  // panel indices: only where this pattern has the input's panels (not its halves).
  auto forced = [&](int a, int b) {
    return static_cast<size_t>(n) == forced_panel_count_ &&
           std::binary_search(forced_pairs_.begin(), forced_pairs_.end(), std::make_pair(a, b));
  };
  for (auto [a, b] : forced_pairs_)
    if (static_cast<size_t>(n) == forced_panel_count_) {
      const double p = std::max(pair_p[a][b], options_.rejoin.pair_probability);
      pair_p[a][b] = pair_p[b][a] = p;
    }
  std::vector<std::pair<int, int>> ordered;
  for (int a = 0; a < n; ++a) {
    if (options_.self_pairs) {
      ordered.emplace_back(a, a);
      out.candidate_pairs.emplace_back(a, a);
    }
    for (int b = a + 1; b < n; ++b)
      if (oracle && oracle->use_pairs
              ? std::find(oracle->pairs.begin(), oracle->pairs.end(), std::make_pair(a, b)) != oracle->pairs.end()
              : forced(a, b) ||
                    (pair_p[a][b] >= threshold_ && within_cap(a, b) && plausible(a, b) &&
                     !(oracle && std::find(oracle->excluded_pairs.begin(), oracle->excluded_pairs.end(),
                                           std::make_pair(a, b)) != oracle->excluded_pairs.end()))) {
        ordered.emplace_back(a, b);
        ordered.emplace_back(b, a);
        out.candidate_pairs.emplace_back(a, b);
      }
  }
  std::vector<Boundary> boundaries = make_boundaries(pattern);
  out.seconds_stage1 = since(t_start);
  if (ordered.empty()) return out;
  const Clock::time_point t_stage2 = Clock::now();

  // Stage 2.
  auto [images2, desc2] = panel_tensors(in2, raster::kStage2Channels.data(),
                                        static_cast<int>(raster::kStage2Channels.size()), seam_input_.raster);
  torch::Tensor pt = torch::empty({static_cast<int64_t>(ordered.size()), 2}, torch::kInt64);
  for (size_t k = 0; k < ordered.size(); ++k) {
    pt[k][0] = ordered[k].first;
    pt[k][1] = ordered[k].second;
  }
  const torch::Tensor boundary = images2.select(1, 1).contiguous();
  if (oracle && !oracle->labels.empty()) {
    SEAMNET_CHECK(static_cast<int64_t>(oracle->labels.size()) == n, "oracle labels: " << oracle->labels.size()
                                                                                        << " for " << n << " panels");
    label_probs = label_probs.clone();
    for (int64_t i = 0; i < n; ++i)
      if (oracle->labels[i] >= 0 && oracle->labels[i] < label_probs.size(1)) {
        label_probs[i].zero_();
        label_probs[i][oracle->labels[i]] = 1.0f;
      }
  }
  torch::Tensor maps;
  if (twin_sources.empty()) {
    maps = seam_->predict(images2, desc2, label_probs, boundary, pt).contiguous();
  } else {
    // Stage 2's graph attention sees the candidate graph: the pairs stage 1 chose are read on their
    // own graph, as without the twins' pairs; the made pairs in a second, small graph of them and
    // the pairs that made them, with the twins' labels exchanged — (a, t) stands for "t is what
    // stage 1 took b for".
    const std::vector<int> partner = twin_exchanges(twin_sources, static_cast<int>(n));
    torch::Tensor twin_labels = label_probs.clone();
    for (int i = 0; i < n; ++i)
      if (partner[static_cast<size_t>(i)] >= 0) twin_labels[i] = label_probs[partner[static_cast<size_t>(i)]];
    std::set<std::pair<int, int>> sources;
    for (const auto& [made, from] : twin_sources) sources.insert(from.begin(), from.end());
    std::vector<int64_t> base, second, made_at, made_in_second;  // rows of `ordered`; rows of `second`
    for (size_t k = 0; k < ordered.size(); ++k) {
      const auto [a, b] = ordered[k];
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const bool is_made = twin_sources.count(key) > 0;
      if (!is_made) base.push_back(static_cast<int64_t>(k));
      if (!is_made && !sources.count(key)) continue;
      if (is_made) {
        made_at.push_back(static_cast<int64_t>(k));
        made_in_second.push_back(static_cast<int64_t>(second.size()));
      }
      second.push_back(static_cast<int64_t>(k));
    }
    auto rows = [](const std::vector<int64_t>& v) { return torch::tensor(v, torch::kInt64); };
    const torch::Tensor base_maps = seam_->predict(images2, desc2, label_probs, boundary, pt.index_select(0, rows(base)));
    const torch::Tensor second_maps =
        seam_->predict(images2, desc2, twin_labels, boundary, pt.index_select(0, rows(second)));
    maps = torch::zeros({static_cast<int64_t>(ordered.size()), base_maps.size(1), base_maps.size(2)}, base_maps.options());
    maps.index_copy_(0, rows(base), base_maps);
    maps.index_copy_(0, rows(made_at), second_maps.index_select(0, rows(made_in_second)));
    maps = maps.contiguous();
  }
  const int64_t plane = maps.size(1) * maps.size(2);
  const float* mp = maps.data_ptr<float>();
  torch::Tensor maps_m;
  if (options_.mirror_average) {
    auto [images2m, desc2m] = panel_tensors(in2m, raster::kStage2Channels.data(),
                                            static_cast<int>(raster::kStage2Channels.size()), seam_input_.raster);
    const torch::Tensor boundary_m = images2m.select(1, 1).contiguous();
    maps_m = seam_->predict(images2m, desc2m, swap_left_right(label_probs), boundary_m, pt).contiguous();
  }
  const float* mpm = maps_m.defined() ? maps_m.data_ptr<float>() : nullptr;
  out.seconds_stage2 = since(t_stage2);
  const Clock::time_point t_rec = Clock::now();

  std::vector<PairEvidence> evidence;
  for (size_t k = 0; k < ordered.size(); ++k) {
    const auto [a, b] = ordered[k];
    if (a > b) continue;
    PairEvidence e;
    e.panel_a = a;
    e.panel_b = b;
    e.pair_probability = a == b ? 1.0 : pair_p[a][b];
    e.a = read_evidence(in2.panels[a].raster, mp + k * plane);
    if (mpm)
      average_with(e.a, read_evidence(in2m.panels[a].raster, mpm + k * plane), boundaries[a].length());
    if (a == b && mean_on_probability(e.a.prob) < options_.self_pair_min_confidence) continue;
    if (a != b) {
      const size_t rev = static_cast<size_t>(
          std::find(ordered.begin(), ordered.end(), std::make_pair(b, a)) - ordered.begin());
      e.b = read_evidence(in2.panels[b].raster, mp + rev * plane);
      if (mpm)
        average_with(e.b, read_evidence(in2m.panels[b].raster, mpm + rev * plane), boundaries[b].length());
    }
    evidence.push_back(std::move(e));
  }
  debug_dump("raw", evidence, pattern, options_.reconstruct.threshold);
  // The maps as read, before the twin and exclusive steps share them out (sew_alike_centres).
  const std::vector<PairEvidence> raw_evidence = options_.alike_centres ? evidence : std::vector<PairEvidence>();
  // Pairs that are candidates only as twins wait aside: each meets only the pair that made it, in
  // the twins' claims below.
  std::vector<PairEvidence> twin_added;
  if (!twin_sources.empty()) {
    std::vector<PairEvidence> base;
    for (PairEvidence& e : evidence)
      (twin_sources.count({e.panel_a, e.panel_b}) ? twin_added : base).push_back(std::move(e));
    evidence = std::move(base);
  }
  // The outline's own junctions: stage 2's canonical boundaries unless they were resampled.
  std::vector<raster::CanonicalBoundary> canon;
  if (seam_input_.canon.resample_spacing_cm > 0) {
    raster::CanonOptions plain = seam_input_.canon;
    plain.resample_spacing_cm = 0;
    canon = raster::canonicalise(pattern, plain);
  } else {
    for (const auto& panel : in2.panels) canon.push_back(panel.boundary);
  }
  // Each panel's corners (stored-loop positions), for the collar, ring and corner steps.
  const std::vector<std::vector<double>> corners = real_vertices(canon, options_.reconstruct.corner_turn_deg);
  std::vector<bool> clockwise;
  if (loops && options_.copies_by_loop_direction)
    for (const Boundary& b : boundaries) clockwise.push_back(b.is_clockwise());
  if (options_.group_candidates)
    assign_interchangeable(evidence, interchangeable, options_.reconstruct.threshold, out.connectivity, max_copies,
                           options_.group_link_probability, clockwise, options_.raise_tube_pairs,
                           options_.copy_slots_apart, options_.chained_tubes, options_.cut_slots ? &corners : nullptr);
  // … and its vertices with a gentler turn, for the twin lengths and the collar steps.
  const std::vector<std::vector<double>> vertices = real_vertices(canon, options_.twins.vertex_turn_deg);
  if (options_.collar_edge_probability > 0) {
    std::vector<double> loop_length;
    for (const Boundary& b : boundaries) loop_length.push_back(b.length());
    believe_collars_by_edge_length(
        evidence, out.labels, edge_lengths(corners, loop_length),
        options_.collar_edge_probability);
  }
  if (options_.ring_interchangeable) {
    std::vector<InterchangeableRing> rings;
    ring_interchangeable(evidence, interchangeable, boundaries, out.connectivity, options_.reconstruct.threshold,
                         options_.reconstruct.min_segment_cm, options_.ring_min_members, &rings);
    if (options_.ring_partners && !rings.empty())
      share_ring_partners(evidence, rings, boundaries, out.connectivity,
                          corners, options_.reconstruct.threshold,
                          options_.reconstruct.min_segment_cm, options_.ring_partner_max_ratio, 3.0,
                          options_.ring_partner_darts);
  }
  if (options_.resolve_twins) {
    // Not a structured binding: the resolver lambda below captures them (C++17 cannot).
    const auto sizes = perimeters_and_areas(in2);
    const std::vector<double>& perimeter = sizes.first;
    const std::vector<double>& area = sizes.second;
    TwinOptions twins = options_.twins;
    twins.by_loop_direction &= loops;
    const std::vector<int> copies = options_.tubes_by_loop_direction ? interchangeable : std::vector<int>();
    resolve_twin_claims(evidence, perimeter, area, vertices, pattern, boundaries, options_.reconstruct, twins, copies,
                        nullptr, out.labels);
    take_twin_places(evidence, std::move(twin_added), twin_sources, [&](std::vector<PairEvidence>& duel) {
      resolve_twin_claims(duel, perimeter, area, vertices, pattern, boundaries, options_.reconstruct, twins, copies,
                          &evidence, out.labels);
    });
  }
  debug_dump("twins", evidence, pattern, options_.reconstruct.threshold);
  if (options_.collar_exchange)
    exchange_collar_partners(evidence, out.labels, interchangeable, options_.collar_exchange_mismatch,
                             options_.collar_exchange_agreement);
  if (options_.exclusive_samples && options_.consistent_rounds > 0)
    keep_consistent_per_sample(evidence, static_cast<int>(n), options_.reconstruct.threshold,
                               options_.consistent_keep_fraction, options_.consistent_rounds);
  else if (options_.exclusive_samples)
    keep_strongest_per_sample(evidence, static_cast<int>(n), options_.exclusive_pair_exponent);
  debug_dump("exclusive", evidence, pattern, options_.reconstruct.threshold);
  ReconstructResult rec = reconstruct_seams(pattern, boundaries, evidence, options_.reconstruct);
  auto dbg = [&](const char* step) { debug_seams(step, rec.seams, pattern); };
  dbg("reconstruct");
  int added = 0;
  if (options_.collar_ungather)
    added += ungather_collar_seams(rec.seams, boundaries, corners, vertices, collars(out.labels),
                                   options_.collar_ungather_options);
  // Each panel's mirror image (itself, its twin or none), for the sides and mirror completion.
  const std::vector<MirrorImage> images = options_.sides_apart || options_.mirror_seams
                                              ? mirror_images(pattern, boundaries, sleeves(out.labels), options_.symmetry)
                                              : std::vector<MirrorImage>();
  if (options_.sides_apart)
    added += keep_sides_apart(rec.seams, images, boundaries, loops ? interchangeable : std::vector<int>());
  dbg("sides");
  if (loops && options_.ring_tails) {
    std::vector<bool> torso(static_cast<size_t>(n)), sleeve(static_cast<size_t>(n));
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
      torso[i] = is_bodice(out.labels[i]);
      sleeve[i] = out.labels[i] == static_cast<int>(PanelLabel::kLeftSleeve) ||
                  out.labels[i] == static_cast<int>(PanelLabel::kRightSleeve);
    }
    added += split_ring_tails(rec.seams, torso, sleeve, boundaries, options_.ring_tail);
  }
  dbg("ring tails");
  if (options_.drop_disagreeing_cm > 0)
    added += drop_disagreeing_seams(rec.seams, boundaries, options_.drop_disagreeing_cm, options_.directions);
  dbg("drop");
  if (options_.close_junctions) {
    JunctionClosureOptions closure = options_.junction_closure;
    closure.displace_copies &= loops;
    added += close_junctions(rec.seams, boundaries, closure);
  }
  dbg("close");
  if (options_.mirror_seams)
    added += complete_by_symmetry(rec.seams, boundaries, images, options_.symmetry);
  dbg("mirror");
  if (options_.alike_centres) {
    std::vector<bool> eligible = collars(out.labels);
    std::vector<double> areas;
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
      eligible[i] = eligible[i] || is_bodice(out.labels[i]);
      areas.push_back(pattern.panels[i].signed_area());
    }
    added += sew_alike_centres(rec.seams, boundaries, areas, corners, raw_evidence, eligible,
                               options_.alike_centre_options, options_.directions);
  }
  dbg("alike centres");
  if (options_.insert_unsewn) {
    std::vector<bool> skirt(static_cast<size_t>(n));
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) skirt[i] = is_skirt(out.labels[i]);
    added += insert_unsewn_panels(rec.seams, boundaries, corners, skirt, options_.insert_options);
  }
  dbg("inserted");
  if (options_.stack_tiers) {
    std::vector<bool> tier(static_cast<size_t>(n));
    for (size_t i = 0; i < static_cast<size_t>(n); ++i)
      tier[i] = is_skirt(out.labels[i]) || out.labels[i] == static_cast<int>(PanelLabel::kWaistband);
    std::vector<bool> cw;
    if (loops)
      for (const Boundary& b : boundaries) cw.push_back(b.is_clockwise());
    added += stack_tiers(rec.seams, boundaries, corners, tier, cw, options_.tier_stack);
  }
  dbg("tiers");
  if (options_.share_junctions)
    added += share_junctions_by_length(rec.seams, boundaries, corners, out.labels, options_.junction_share);
  if (options_.trim_corners || options_.sharp_corners) {
    const std::vector<std::vector<double>> sharp = real_vertices(canon, options_.sharp_turn_deg);
    if (options_.trim_corners)
      added += trim_to_agreeing_corners(rec.seams, boundaries, corners, sharp, options_.corner_trim);
    if (options_.sharp_corners)
      added += snap_to_sharp_corners(rec.seams, boundaries, corners, sharp, options_.sharp_corner_options);
  }
  if (options_.extend_to_corners)
    added += extend_to_corners(rec.seams, boundaries, corners, options_.corner_extension);
  if (added > 0) classify_seams(rec.seams, pattern, boundaries);
  if (options_.uncross_seams) uncross_by_junctions(rec.seams, boundaries, options_.directions);
  if (options_.junction_directions) orient_by_junctions(rec.seams, boundaries, options_.directions, collars(out.labels));
  if (options_.align_vertices) {
    // Every vertex of the outline, however gentle its turn: a hip point joins a line to a curve
    // without one.
    if (align_at_vertices(rec.seams, boundaries, real_vertices(canon, 0.0), options_.vertex_align) > 0)
      classify_seams(rec.seams, pattern, boundaries);
  }
  out.warnings = std::move(rec.warnings);
  // The stitch writer must accept the seams.
  out.seams = writable_seams(pattern, std::move(rec.seams), out.warnings);
  out.seconds_reconstruct = since(t_rec);
  return out;
}

}  // namespace seamnet
