#include "seamnet/eval/stitch_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "seamnet/core/error.h"

namespace seamnet {
namespace {

std::pair<int, int> pair_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Distance from the predicted partner of position `pos` on v.panel_a (by the seams in `against`,
// on v.panel_b) to `truth`: the nearest of them, or −1 when none partners it on v.panel_b.
double partner_distance(const std::vector<Boundary>& bs, const Seam& v, double pos, const Vec2& truth,
                        const std::vector<Seam>& against) {
  double best = -1;
  for (const Seam& o : against) {
    int q;
    double qpos;
    if (!seam_partner(o, v.panel_a, pos, bs, &q, &qpos) || q != v.panel_b) continue;
    const double d = (bs[q].point_at(qpos) - truth).norm();
    if (best < 0 || d < best) best = d;
  }
  return best;
}

// Samples both sides of each seam in `from`; checks each against `against`. Adds to the totals
// per type of the sampled seam and, with labels, to by_labels[pair][slot], [slot + 1].
void point_check(const std::vector<Boundary>& bs, const std::vector<Seam>& from, const std::vector<Seam>& against,
                 const StitchMetricsOptions& opt, long* total, long* right, std::array<long, kNumSeamTypes>* t_total,
                 std::array<long, kNumSeamTypes>* t_right, StitchCounts* by_labels, int slot) {
  const std::vector<int>& labels = opt.panel_labels;
  SEAMNET_CHECK(labels.empty() || labels.size() == bs.size(),
                "stitch metrics: " << labels.size() << " panel labels for " << bs.size() << " panels");
  for (const Seam& s : from) {
    std::array<long, 4>* tally = nullptr;
    if (!labels.empty()) {
      const int la = labels[static_cast<size_t>(s.panel_a)], lb = labels[static_cast<size_t>(s.panel_b)];
      tally = &by_labels->by_labels[{std::min(la, lb), std::max(la, lb)}];
    }
    for (int side = 0; side < 2; ++side) {
      const Seam v = side == 0 ? s : flip_sides(s);
      const Boundary& ba = bs[v.panel_a];
      const Boundary& bb = bs[v.panel_b];
      int n = std::max(1, static_cast<int>(std::floor(v.a.length_cm / opt.step_cm)));
      for (int k = 0; k < n; ++k) {
        double u = (k + 0.5) / n;
        double pos = ba.wrap(v.a.start_cm + u * v.a.length_cm);
        Vec2 truth = bb.point_at(v.partner_position(u, bb));
        const double d = partner_distance(bs, v, pos, truth, against);
        const bool ok = d >= 0 && d <= opt.tol_cm;
        ++*total;
        ++(*t_total)[static_cast<int>(s.type)];
        if (tally) ++(*tally)[static_cast<size_t>(slot)];
        if (ok) {
          ++*right;
          ++(*t_right)[static_cast<int>(s.type)];
          if (tally) ++(*tally)[static_cast<size_t>(slot + 1)];
        }
      }
    }
  }
}

// SEAMNET_DEBUG_POINTS: prints each seam side whose samples miss (panel, interval, wrong / all,
// the mean distance of the wrong ones to the true partner point; -1: no partner on that panel).
void debug_points(const std::vector<Boundary>& bs, const std::vector<Seam>& from, const std::vector<Seam>& against,
                  const StitchMetricsOptions& opt, const char* tag) {
  for (const Seam& s : from)
    for (int side = 0; side < 2; ++side) {
      const Seam v = side == 0 ? s : flip_sides(s);
      const Boundary& bb = bs[v.panel_b];
      int n = std::max(1, static_cast<int>(std::floor(v.a.length_cm / opt.step_cm))), wrong = 0, none = 0;
      double dist = 0;
      for (int k = 0; k < n; ++k) {
        double u = (k + 0.5) / n;
        double pos = bs[v.panel_a].wrap(v.a.start_cm + u * v.a.length_cm);
        Vec2 truth = bb.point_at(v.partner_position(u, bb));
        const double best = partner_distance(bs, v, pos, truth, against);
        if (best >= 0 && best <= opt.tol_cm) continue;
        ++wrong;
        if (best < 0) ++none; else dist += best;
      }
      if (wrong > 0)
        std::fprintf(stderr, "points %s panel_%d [%.1f +%.1f] -> panel_%d: %d / %d wrong (%d unpartnered, mean %.1f cm)\n",
                     tag, v.panel_a, v.a.start_cm, v.a.length_cm, v.panel_b, wrong, n, none,
                     wrong > none ? dist / (wrong - none) : -1.0);
    }
}

double iou(const BoundaryInterval& x, const BoundaryInterval& y, double L) {
  double inter = interval_overlap(x, y, L);
  double uni = std::min(x.length_cm, L) + std::min(y.length_cm, L) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

// Best two-sided IoU of p against g (trying the swapped orientation too).
double seam_iou(const Seam& g, const Seam& p, const std::vector<Boundary>& bs) {
  double best = 0;
  for (int side = 0; side < 2; ++side) {
    const Seam v = side == 0 ? p : flip_sides(p);
    if (v.panel_a != g.panel_a || v.panel_b != g.panel_b) continue;
    best = std::max(best, std::min(iou(g.a, v.a, bs[g.panel_a].length()), iou(g.b, v.b, bs[g.panel_b].length())));
  }
  return best;
}

// Total seam length per (pair, panel) and the intervals, for RLE and Dice.
using SideKey = std::tuple<int, int, int>;  // pair lo, pair hi, panel
std::map<SideKey, std::vector<BoundaryInterval>> sides_by_pair(const std::vector<Seam>& seams) {
  std::map<SideKey, std::vector<BoundaryInterval>> out;
  for (const Seam& s : seams) {
    auto [lo, hi] = pair_key(s.panel_a, s.panel_b);
    out[{lo, hi, s.panel_a}].push_back(s.a);
    out[{lo, hi, s.panel_b}].push_back(s.b);
  }
  return out;
}

double total_length(const std::vector<BoundaryInterval>& v) {
  double sum = 0;
  for (const auto& i : v) sum += i.length_cm;
  return sum;
}

}  // namespace

void StitchCounts::add(const StitchCounts& o) {
  point_gt += o.point_gt;
  point_gt_right += o.point_gt_right;
  point_pred += o.point_pred;
  point_pred_right += o.point_pred_right;
  for (int t = 0; t < kNumSeamTypes; ++t) {
    type_gt[t] += o.type_gt[t];
    type_gt_right[t] += o.type_gt_right[t];
    type_pred[t] += o.type_pred[t];
    type_pred_right[t] += o.type_pred_right[t];
  }
  seam_gt += o.seam_gt;
  seam_pred += o.seam_pred;
  seam_matched += o.seam_matched;
  pair_gt += o.pair_gt;
  pair_pred += o.pair_pred;
  pair_matched += o.pair_matched;
  rle_sum += o.rle_sum;
  rle_n += o.rle_n;
  overlap_seams += o.overlap_seams;
  dice_inter += o.dice_inter;
  dice_total += o.dice_total;
  garments += o.garments;
  garments_success += o.garments_success;
  for (const auto& [key, v] : o.by_labels) {
    std::array<long, 4>& mine = by_labels[key];
    for (size_t k = 0; k < 4; ++k) mine[k] += v[k];
  }
}

double f1(double p, double r) { return p + r > 0 ? 2 * p * r / (p + r) : 0.0; }

StitchScores score(const StitchCounts& c) {
  auto ratio = [](double a, double b, double empty) { return b > 0 ? a / b : empty; };
  StitchScores s;
  s.point_recall = ratio(c.point_gt_right, c.point_gt, 1.0);
  s.point_precision = ratio(c.point_pred_right, c.point_pred, c.point_gt == 0 ? 1.0 : 0.0);
  s.point_f1 = f1(s.point_precision, s.point_recall);
  s.seam_recall = ratio(c.seam_matched, c.seam_gt, 1.0);
  s.seam_precision = ratio(c.seam_matched, c.seam_pred, c.seam_gt == 0 ? 1.0 : 0.0);
  s.seam_f1 = f1(s.seam_precision, s.seam_recall);
  s.conn_recall = ratio(c.pair_matched, c.pair_gt, 1.0);
  s.conn_precision = ratio(c.pair_matched, c.pair_pred, c.pair_gt == 0 ? 1.0 : 0.0);
  s.conn_f1 = f1(s.conn_precision, s.conn_recall);
  s.rle = ratio(c.rle_sum, static_cast<double>(c.rle_n), 0.0);
  s.overlap_ratio = ratio(c.overlap_seams, c.seam_pred, 0.0);
  s.boundary_dice = ratio(2 * c.dice_inter, c.dice_total, 1.0);
  s.success_rate = ratio(c.garments_success, c.garments, 0.0);
  for (int t = 0; t < kNumSeamTypes; ++t) {
    s.type_recall[t] = ratio(c.type_gt_right[t], c.type_gt[t], 1.0);
    s.type_precision[t] = ratio(c.type_pred_right[t], c.type_pred[t], 1.0);
    s.type_f1[t] = f1(s.type_precision[t], s.type_recall[t]);
  }
  return s;
}

StitchCounts evaluate_stitches(const std::vector<Boundary>& bs, const std::vector<Seam>& truth,
                               const std::vector<Seam>& pred, const StitchMetricsOptions& opt) {
  StitchCounts c;
  c.garments = 1;
  point_check(bs, truth, pred, opt, &c.point_gt, &c.point_gt_right, &c.type_gt, &c.type_gt_right, &c, 0);
  point_check(bs, pred, truth, opt, &c.point_pred, &c.point_pred_right, &c.type_pred, &c.type_pred_right, &c, 2);

  // Seam matching: greedy by IoU.
  c.seam_gt = static_cast<long>(truth.size());
  c.seam_pred = static_cast<long>(pred.size());
  std::vector<std::tuple<double, int, int>> cand;
  for (size_t g = 0; g < truth.size(); ++g)
    for (size_t p = 0; p < pred.size(); ++p) {
      double v = seam_iou(truth[g], pred[p], bs);
      if (v >= opt.iou) cand.emplace_back(v, static_cast<int>(g), static_cast<int>(p));
    }
  std::sort(cand.rbegin(), cand.rend());
  std::vector<bool> g_used(truth.size()), p_used(pred.size());
  for (auto [v, g, p] : cand) {
    if (g_used[g] || p_used[p]) continue;
    g_used[g] = p_used[p] = true;
    ++c.seam_matched;
  }

  // Connectivity over pairs of different panels.
  std::set<std::pair<int, int>> gp, pp;
  for (const Seam& s : truth)
    if (s.panel_a != s.panel_b) gp.insert(pair_key(s.panel_a, s.panel_b));
  for (const Seam& s : pred)
    if (s.panel_a != s.panel_b) pp.insert(pair_key(s.panel_a, s.panel_b));
  c.pair_gt = static_cast<long>(gp.size());
  c.pair_pred = static_cast<long>(pp.size());
  for (const auto& k : pp) c.pair_matched += gp.count(k);

  // RLE and boundary Dice per (pair, panel side).
  auto gs = sides_by_pair(truth), ps = sides_by_pair(pred);
  for (const auto& [key, giv] : gs) {
    double lg = total_length(giv);
    auto it = ps.find(key);
    double lp = it == ps.end() ? 0.0 : total_length(it->second);
    if (lg > 0) {
      c.rle_sum += std::abs(lp - lg) / lg;
      ++c.rle_n;
    }
    if (it != ps.end()) {
      double L = bs[std::get<2>(key)].length();
      for (const auto& a : giv)
        for (const auto& b : it->second) c.dice_inter += interval_overlap(a, b, L);
    }
  }
  for (const auto& [key, v] : gs) c.dice_total += total_length(v);
  for (const auto& [key, v] : ps) c.dice_total += total_length(v);

  // Overlaps between predicted sides on the same panel (a self-seam's two sides count too).
  struct Side {
    int seam, panel;
    BoundaryInterval iv;
  };
  std::vector<Side> sides;
  for (size_t i = 0; i < pred.size(); ++i) {
    sides.push_back({static_cast<int>(i), pred[i].panel_a, pred[i].a});
    sides.push_back({static_cast<int>(i), pred[i].panel_b, pred[i].b});
  }
  std::vector<bool> overlapped(pred.size());
  for (size_t i = 0; i < sides.size(); ++i)
    for (size_t j = i + 1; j < sides.size(); ++j) {
      if (sides[i].panel != sides[j].panel) continue;
      if (interval_overlap(sides[i].iv, sides[j].iv, bs[sides[i].panel].length()) > opt.overlap_tol_cm)
        overlapped[sides[i].seam] = overlapped[sides[j].seam] = true;
    }
  for (bool o : overlapped) c.overlap_seams += o;

  StitchScores s = score(c);
  c.garments_success = s.point_f1 >= opt.success_f1 ? 1 : 0;
  return c;
}

namespace {

// Moves one side (interval `iv` on panel `from`) to panel `to`; returns whether its direction flips.
bool move_side(BoundaryInterval& iv, const raster::CanonicalBoundary& from, const raster::CanonicalBoundary& to) {
  iv = to.interval_to_stored(from.interval_from_stored(iv));
  return from.reversed() != to.reversed();
}

}  // namespace

std::vector<Seam> permute_seams(const std::vector<Seam>& seams, const std::vector<int>& perm,
                                const std::vector<raster::CanonicalBoundary>& canonical) {
  std::vector<Seam> out = seams;
  for (Seam& s : out) {
    const int a = s.panel_a, b = s.panel_b;
    SEAMNET_CHECK(a >= 0 && b >= 0 && a < static_cast<int>(perm.size()) && b < static_cast<int>(perm.size()),
                  "permute_seams: seam panel out of range");
    if (perm[a] != a) {
      s.panel_a = perm[a];
      if (move_side(s.a, canonical[a], canonical[perm[a]])) {
        // A's start is now the old end: u_a ↦ 1 − u_a, and B is read from its other end.
        s.knots = knots_from_a_end(s.knots);
        s.reversed = !s.reversed;
      }
    }
    if (perm[b] != b) {
      s.panel_b = perm[b];
      // B's start is now the old end: the same u_b, read from the other end.
      if (move_side(s.b, canonical[b], canonical[perm[b]])) s.reversed = !s.reversed;
    }
  }
  return out;
}

namespace {

// Per panel, its in-group partners (seams between two members of one group) in a cycle through
// the whole group, or empty when the in-group seams are not one such cycle.
std::vector<int> group_cycle(const std::vector<int>& members, const std::vector<int>& group,
                             const std::vector<Seam>& seams) {
  std::map<int, std::set<int>> next;
  for (const Seam& s : seams)
    if (s.panel_a != s.panel_b && group[s.panel_a] == group[s.panel_b] && group[s.panel_a] == group[members[0]]) {
      next[s.panel_a].insert(s.panel_b);
      next[s.panel_b].insert(s.panel_a);
    }
  if (members.size() < 3) return {};
  for (int m : members)
    if (next[m].size() != 2) return {};
  std::vector<int> cycle{members[0]};
  int prev = -1, cur = members[0];
  while (true) {
    const int to = *next[cur].begin() != prev ? *next[cur].begin() : *next[cur].rbegin();
    if (to == members[0]) break;
    if (std::find(cycle.begin(), cycle.end(), to) != cycle.end()) return {};
    cycle.push_back(to);
    prev = cur;
    cur = to;
  }
  return cycle.size() == members.size() ? cycle : std::vector<int>{};
}

}  // namespace

std::vector<std::vector<int>> renaming_starts(const std::vector<Boundary>& boundaries, const std::vector<int>& group,
                                              const std::vector<Seam>& truth, const std::vector<Seam>& predicted) {
  const size_t n = group.size();
  std::map<int, std::vector<int>> members;
  for (size_t i = 0; i < n; ++i) members[group[i]].push_back(static_cast<int>(i));
  // Votes: predicted member m sews stretch x of an outside panel q; the truth sews member m' there.
  std::vector<std::vector<double>> vote(n, std::vector<double>(n, 0.0));
  for (const Seam& p : predicted)
    for (int side = 0; side < 2; ++side) {
      const int m = side == 0 ? p.panel_a : p.panel_b, q = side == 0 ? p.panel_b : p.panel_a;
      const BoundaryInterval& on_q = side == 0 ? p.b : p.a;
      if (m == q || group[m] == group[q] || members[group[m]].size() < 2) continue;
      for (const Seam& t : truth)
        for (int tside = 0; tside < 2; ++tside) {
          const int mt = tside == 0 ? t.panel_a : t.panel_b, qt = tside == 0 ? t.panel_b : t.panel_a;
          if (qt != q || mt == qt || group[mt] != group[m]) continue;
          vote[m][mt] += interval_overlap(on_q, tside == 0 ? t.b : t.a, boundaries[q].length());
        }
    }
  std::vector<int> voted(n);
  for (size_t i = 0; i < n; ++i) voted[i] = static_cast<int>(i);
  for (const auto& [g, m] : members) {
    if (m.size() < 2) continue;
    std::vector<std::tuple<double, int, int>> offers;
    for (int a : m)
      for (int b : m)
        if (vote[a][b] > 0) offers.emplace_back(-vote[a][b], a, b);
    std::sort(offers.begin(), offers.end());
    std::map<int, int> to;
    std::set<int> taken;
    for (const auto& [v, a, b] : offers)
      if (!to.count(a) && !taken.count(b)) {
        to[a] = b;
        taken.insert(b);
      }
    for (int a : m)  // the rest: themselves where free, else what is left
      if (!to.count(a) && !taken.count(a)) {
        to[a] = a;
        taken.insert(a);
      }
    for (int a : m)
      if (!to.count(a))
        for (int b : m)
          if (!taken.count(b)) {
            to[a] = b;
            taken.insert(b);
            break;
          }
    for (int a : m) voted[a] = to[a];
  }
  std::vector<std::vector<int>> starts{voted};
  // Rings: each turn and reflection of the predicted cycle onto the true one.
  for (const auto& [g, m] : members) {
    const std::vector<int> pc = group_cycle(m, group, predicted), tc = group_cycle(m, group, truth);
    if (pc.empty() || tc.empty()) continue;
    const int64_t k = static_cast<int64_t>(pc.size());
    for (int64_t r = 0; r < k; ++r)
      for (int64_t dir : {1, -1}) {
        std::vector<int> start = voted;
        for (int64_t i = 0; i < k; ++i) start[pc[i]] = tc[((r + dir * i) % k + k) % k];
        starts.push_back(std::move(start));
      }
  }
  return starts;
}

StitchCounts evaluate_stitches_interchangeable(const std::vector<Boundary>& boundaries,
                                               const std::vector<raster::CanonicalBoundary>& canonical,
                                               const std::vector<int>& group, const std::vector<Seam>& truth,
                                               const std::vector<Seam>& predicted,
                                               const StitchMetricsOptions& options, std::vector<int>* perm_out) {
  constexpr size_t kMaxGroup = 24;
  const size_t n = boundaries.size();
  SEAMNET_CHECK(canonical.size() == n && group.size() == n, "evaluate_stitches_interchangeable: "
                                                                << n << " boundaries, " << canonical.size()
                                                                << " canonical, " << group.size() << " groups");
  std::vector<int> perm(n);
  for (size_t i = 0; i < n; ++i) perm[i] = static_cast<int>(i);
  StitchCounts best = evaluate_stitches(boundaries, truth, predicted, options);
  auto right = [](const StitchCounts& c) { return c.point_gt_right + c.point_pred_right; };
  std::map<int, std::vector<int>> members;
  for (size_t i = 0; i < n; ++i) members[group[i]].push_back(static_cast<int>(i));
  bool any = false;
  for (const auto& [g, m] : members) any |= m.size() >= 2 && m.size() <= kMaxGroup;
  if (any) {
    // Other starting points (swaps alone get stuck: turning a ring of twelve gores takes many
    // swaps, none of which helps on its own); the best start is climbed from.
    std::vector<std::vector<int>> starts = renaming_starts(boundaries, group, truth, predicted);
    // Chained votes: a group's votes are cast through the panels it is sewn to, which may be
    // renamed themselves (cuffs on congruent sleeves, cuff skirts on congruent cuffs). Vote again
    // on the renamed prediction and compose, until the renaming stops changing.
    std::vector<int> chained = starts.front();
    for (int round = 0; round < 4; ++round) {
      const std::vector<int> again =
          renaming_starts(boundaries, group, truth, permute_seams(predicted, chained, canonical)).front();
      std::vector<int> composed(n);
      for (size_t i = 0; i < n; ++i) composed[i] = again[static_cast<size_t>(chained[i])];
      if (composed == chained) break;
      chained = std::move(composed);
      starts.push_back(chained);
    }
    for (const std::vector<int>& start : starts) {
      const StitchCounts c = evaluate_stitches(boundaries, truth, permute_seams(predicted, start, canonical), options);
      if (right(c) > right(best)) {
        best = c;
        perm = start;
      }
    }
  }
  for (int pass = 0; any && pass < 8; ++pass) {
    bool improved = false;
    for (const auto& [g, m] : members) {
      if (m.size() < 2 || m.size() > kMaxGroup) continue;
      for (size_t x = 0; x < m.size(); ++x)
        for (size_t y = x + 1; y < m.size(); ++y) {
          std::swap(perm[m[x]], perm[m[y]]);
          const StitchCounts c = evaluate_stitches(boundaries, truth, permute_seams(predicted, perm, canonical), options);
          if (right(c) > right(best)) {
            best = c;
            improved = true;
          } else {
            std::swap(perm[m[x]], perm[m[y]]);
          }
        }
    }
    if (!improved) break;
  }
  if (std::getenv("SEAMNET_DEBUG_POINTS")) {
    const std::vector<Seam> renamed = permute_seams(predicted, perm, canonical);
    debug_points(boundaries, truth, renamed, options, "missed");
    debug_points(boundaries, renamed, truth, options, "false");
  }
  if (perm_out) *perm_out = perm;
  return best;
}

}  // namespace seamnet
