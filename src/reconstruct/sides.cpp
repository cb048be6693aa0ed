#include "seamnet/reconstruct/sides.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>

#include "seamnet/core/error.h"

namespace seamnet {

namespace {

// A seam between members of two different pairs of twins: it asks for
// choice[g1] XOR choice[g2] == parity (the members' indices in their pairs XORed).
struct Link {
  size_t seam;
  int g1, g2, parity;
  double weight;
};

// How a panel's outline lies on its twin's: p ↦ (2·axis_x − p.x, p.y) + shift (a mirror twin) or
// p ↦ p + shift (a copy); `flips`: the image of a stretch runs backwards on the twin.
struct TwinMap {
  bool reflect = true;
  double axis_x = 0;
  Vec2 shift = Vec2::Zero();
  bool flips = false;
};

}  // namespace

int keep_sides_apart(std::vector<Seam>& seams, const std::vector<MirrorImage>& images,
                     const std::vector<Boundary>& boundaries, const std::vector<int>& copies,
                     const SidesOptions& options) {
  const size_t n = images.size();
  SEAMNET_CHECK(boundaries.size() == n && (copies.empty() || copies.size() == n),
                "keep_sides_apart: " << n << " mirror images for " << boundaries.size() << " boundaries and "
                                     << copies.size() << " copy groups");
  // pair_of[p]: index of p's pair of twins (−1: none), index_in[p] ∈ {0, 1}; onto[p] takes p's
  // outline onto its twin's.
  std::vector<int> pair_of(n, -1), index_in(n, 0), twin(n, -1);
  std::vector<TwinMap> onto(n);
  int pairs = 0;
  auto link = [&](size_t p, size_t q) {
    pair_of[p] = pair_of[q] = pairs++;
    index_in[q] = 1;
    twin[p] = static_cast<int>(q);
    twin[q] = static_cast<int>(p);
  };
  for (size_t p = 0; p < n; ++p) {
    const int q = images[p].panel;
    if (q < 0 || static_cast<size_t>(q) <= p || static_cast<size_t>(q) >= n || images[static_cast<size_t>(q)].panel != static_cast<int>(p))
      continue;
    link(p, static_cast<size_t>(q));
    for (size_t i : {p, static_cast<size_t>(q)}) onto[i] = {true, images[i].axis_x, images[i].shift, images[i].flips};
  }
  // Two copies (and no third) without mirror twins: the translation takes one onto the other.
  if (!copies.empty()) {
    std::map<int, std::vector<size_t>> members;
    for (size_t p = 0; p < n; ++p) members[copies[p]].push_back(p);
    auto corner = [&](size_t p) {
      Vec2 lo(1e300, 1e300);
      const Boundary& b = boundaries[p];
      for (int k = 0; k < 256; ++k) lo = lo.cwiseMin(b.point_at(b.length() * k / 256.0));
      return lo;
    };
    for (const auto& [g, m] : members) {
      if (m.size() != 2 || twin[m[0]] >= 0 || twin[m[1]] >= 0) continue;
      // Copies drawn opposite ways are a front and a back (GarmentCode), not a left and a right.
      if (boundaries[m[0]].is_clockwise() != boundaries[m[1]].is_clockwise()) continue;
      link(m[0], m[1]);
      // A translation keeps the direction, and both loops run one way: the image runs forward.
      onto[m[0]] = {false, 0.0, corner(m[1]) - corner(m[0]), false};
      onto[m[1]] = {false, 0.0, corner(m[0]) - corner(m[1]), false};
    }
  }
  if (pairs < 2) return 0;
  std::vector<Link> links;
  for (size_t k = 0; k < seams.size(); ++k) {
    const Seam& s = seams[k];
    if (s.panel_a < 0 || s.panel_b < 0 || s.panel_a == s.panel_b) continue;
    const auto a = static_cast<size_t>(s.panel_a), b = static_cast<size_t>(s.panel_b);
    SEAMNET_CHECK(a < n && b < n, "keep_sides_apart: seam panel out of range");
    if (pair_of[a] < 0 || pair_of[b] < 0 || pair_of[a] == pair_of[b]) continue;
    links.push_back({k, pair_of[a], pair_of[b], index_in[a] ^ index_in[b],
                     std::min(s.a.length_cm, s.b.length_cm)});
  }
  if (links.empty()) return 0;

  // Connected sets of pairs (by links), each decided on its own.
  std::vector<int> comp(static_cast<size_t>(pairs), -1);
  std::vector<std::vector<size_t>> adjacent(static_cast<size_t>(pairs));
  for (size_t l = 0; l < links.size(); ++l) {
    adjacent[static_cast<size_t>(links[l].g1)].push_back(l);
    adjacent[static_cast<size_t>(links[l].g2)].push_back(l);
  }
  std::vector<int> choice(static_cast<size_t>(pairs), 0);
  for (int start = 0; start < pairs; ++start) {
    if (comp[static_cast<size_t>(start)] >= 0 || adjacent[static_cast<size_t>(start)].empty()) continue;
    std::vector<int> nodes{start};
    comp[static_cast<size_t>(start)] = start;
    for (size_t i = 0; i < nodes.size(); ++i)
      for (size_t l : adjacent[static_cast<size_t>(nodes[i])]) {
        const int other = links[l].g1 == nodes[i] ? links[l].g2 : links[l].g1;
        if (comp[static_cast<size_t>(other)] < 0) {
          comp[static_cast<size_t>(other)] = start;
          nodes.push_back(other);
        }
      }
    std::vector<size_t> own;
    for (size_t l = 0; l < links.size(); ++l)
      if (comp[static_cast<size_t>(links[l].g1)] == start) own.push_back(l);
    auto agreement = [&](const std::vector<int>& c) {
      double w = 0;
      for (size_t l : own)
        if ((c[static_cast<size_t>(links[l].g1)] ^ c[static_cast<size_t>(links[l].g2)]) == links[l].parity)
          w += links[l].weight;
      return w;
    };
    if (static_cast<int>(nodes.size()) <= options.max_exhaustive_groups) {
      // The first pair's choice is free (the two sides' names): 2^(k−1) assignments.
      std::vector<int> best = choice, c = choice;
      double best_w = -1;
      const size_t k = nodes.size();
      for (uint32_t bits = 0; bits < (1u << (k - 1)); ++bits) {
        c[static_cast<size_t>(nodes[0])] = 0;
        for (size_t i = 1; i < k; ++i) c[static_cast<size_t>(nodes[i])] = static_cast<int>((bits >> (i - 1)) & 1u);
        const double w = agreement(c);
        if (w > best_w + 1e-9) {
          best_w = w;
          best = c;
        }
      }
      choice = best;
    } else {
      // One pair at a time: each takes the choice its decided neighbours weigh most.
      std::vector<bool> decided(static_cast<size_t>(pairs), false);
      decided[static_cast<size_t>(nodes[0])] = true;
      for (size_t done = 1; done < nodes.size(); ++done) {
        int best_node = -1;
        double best_w = -1, best_vote = 0;
        for (int g : nodes) {
          if (decided[static_cast<size_t>(g)]) continue;
          double vote = 0, total = 0;  // vote > 0: choice 1
          for (size_t l : adjacent[static_cast<size_t>(g)]) {
            const int other = links[l].g1 == g ? links[l].g2 : links[l].g1;
            if (!decided[static_cast<size_t>(other)]) continue;
            const int want = choice[static_cast<size_t>(other)] ^ links[l].parity;
            vote += want ? links[l].weight : -links[l].weight;
            total += links[l].weight;
          }
          if (total > best_w) {
            best_w = total;
            best_node = g;
            best_vote = vote;
          }
        }
        if (best_node < 0) break;
        choice[static_cast<size_t>(best_node)] = best_vote > 0 ? 1 : 0;
        decided[static_cast<size_t>(best_node)] = true;
      }
    }
  }

  // The seams that still join two sides, and for each the end to move.
  std::vector<size_t> crossing;
  for (const Link& l : links)
    if ((choice[static_cast<size_t>(l.g1)] ^ choice[static_cast<size_t>(l.g2)]) != l.parity) crossing.push_back(l.seam);
  if (crossing.empty()) return 0;
  std::vector<bool> moving(seams.size(), false);
  for (size_t k : crossing) moving[k] = true;
  // Share of `iv` (on panel p) that seams staying where they are already sew.
  auto sewn_share = [&](int p, const BoundaryInterval& iv) {
    const double loop = boundaries[static_cast<size_t>(p)].length();
    double sewn = 0;
    for (size_t k = 0; k < seams.size(); ++k) {
      if (moving[k]) continue;
      const Seam& s = seams[k];
      if (s.panel_a == p) sewn += interval_overlap(iv, s.a, loop);
      if (s.panel_b == p && s.panel_b != s.panel_a) sewn += interval_overlap(iv, s.b, loop);
    }
    return iv.length_cm > 0 ? sewn / iv.length_cm : 1.0;
  };
  // Side x of panel i moved onto its twin (the reflection reverses its direction where the two
  // loops run the same way round, as in complete_by_symmetry).
  auto image_of = [&](const BoundaryInterval& x, size_t i) {
    const TwinMap& m = onto[i];
    return side_image(x, boundaries[i], boundaries[static_cast<size_t>(twin[i])], m.axis_x, m.shift, m.reflect, m.flips);
  };
  auto moved_end = [&](const Seam& s, bool end_a) {
    Seam t = s;
    const auto p = static_cast<size_t>(end_a ? s.panel_a : s.panel_b);
    const bool flips = onto[p].flips;
    if (end_a) {
      t.panel_a = twin[p];
      t.a = image_of(s.a, p);
      if (flips) t.knots = knots_from_a_end(s.knots);  // A's start is now the old end
    } else {
      t.panel_b = twin[p];
      t.b = image_of(s.b, p);
    }
    if (flips) t.reversed = !t.reversed;
    t.stitches.clear();
    return t;
  };
  int moved = 0;
  for (size_t k : crossing) {
    const Seam& s = seams[k];
    const Seam ta = moved_end(s, true), tb = moved_end(s, false);
    const double share_a = sewn_share(ta.panel_a, ta.a), share_b = sewn_share(tb.panel_b, tb.b);
    // An image much shorter or longer than the side is no image of it.
    auto same_length = [](const BoundaryInterval& x, const BoundaryInterval& y) {
      return std::abs(x.length_cm - y.length_cm) <= 0.1 * std::max(x.length_cm, y.length_cm);
    };
    const bool ok_a = same_length(ta.a, s.a) && share_a <= options.max_overlap;
    const bool ok_b = same_length(tb.b, s.b) && share_b <= options.max_overlap;
    if (!ok_a && !ok_b) continue;
    const bool use_a = ok_a && (!ok_b || share_a < share_b);
    seams[k] = use_a ? ta : tb;
    moving[k] = false;  // it stays where it is now
    ++moved;
  }
  return moved;
}

}  // namespace seamnet
