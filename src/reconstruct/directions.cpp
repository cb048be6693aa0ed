#include "seamnet/reconstruct/directions.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <set>

namespace seamnet {
namespace {

// Partners of the seams (other than `skip`) with a side on `panel` that starts or ends within tol of
// `pos`; a self seam's partner is the panel itself.
std::set<int> neighbours(const std::vector<Seam>& seams, size_t skip, int panel, double pos, const Boundary& b,
                         double tol) {
  std::set<int> out;
  for (size_t k = 0; k < seams.size(); ++k) {
    if (k == skip) continue;
    const Seam& s = seams[k];
    for (int side = 0; side < 2; ++side) {
      const int p = side == 0 ? s.panel_a : s.panel_b;
      if (p != panel) continue;
      const BoundaryInterval& iv = side == 0 ? s.a : s.b;
      if (b.loop_distance(iv.start_cm, pos) < tol || b.loop_distance(iv.start_cm + iv.length_cm, pos) < tol)
        out.insert(side == 0 ? s.panel_b : s.panel_a);
    }
  }
  return out;
}

// Number of seams between panels c and d (either way round).
long seams_between(const std::vector<Seam>& seams, int c, int d) {
  return std::count_if(seams.begin(), seams.end(), [&](const Seam& s) { return joins(s, c, d); });
}

}  // namespace

int junction_agreement(const std::vector<Seam>& seams, size_t k, bool reversed, const std::vector<Boundary>& boundaries,
                       const DirectionOptions& options) {
  const Seam& s = seams[k];
  const Boundary& ba = boundaries[static_cast<size_t>(s.panel_a)];
  const Boundary& bb = boundaries[static_cast<size_t>(s.panel_b)];
  const double a_ends[2] = {s.a.start_cm, s.a.start_cm + s.a.length_cm};
  double b_ends[2] = {s.b.start_cm, s.b.start_cm + s.b.length_cm};
  if (reversed) std::swap(b_ends[0], b_ends[1]);
  int score = 0;
  for (int e = 0; e < 2; ++e) {
    std::set<int> c = neighbours(seams, k, s.panel_a, a_ends[e], ba, options.junction_tol_cm);
    std::set<int> d = neighbours(seams, k, s.panel_b, b_ends[e], bb, options.junction_tol_cm);
    c.erase(s.panel_b);
    d.erase(s.panel_a);
    if (c.empty() || d.empty()) continue;
    bool agree = false;
    for (int x : c)
      for (int y : d) agree = agree || x == y || seams_between(seams, x, y) > 0;
    score += agree ? 1 : -1;
  }
  return score;
}

int orient_by_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                        const DirectionOptions& options, const std::vector<bool>& bands) {
  auto band = [&](int p) { return static_cast<size_t>(p) < bands.size() && bands[static_cast<size_t>(p)]; };
  std::vector<bool> turn(seams.size(), false);
  for (size_t k = 0; k < seams.size(); ++k) {
    const Seam& s = seams[k];
    if (s.panel_a == s.panel_b || !s.reversed) continue;
    if (seams_between(seams, s.panel_a, s.panel_b) != 1) continue;
    // Decided on the seams as they came: the neighbour sets do not depend on directions.
    const int forward = junction_agreement(seams, k, false, boundaries, options);
    const int reverse = junction_agreement(seams, k, true, boundaries, options);
    const int max_reverse = band(s.panel_a) && band(s.panel_b)   ? options.max_reverse_agreement_bands
                            : band(s.panel_a) || band(s.panel_b) ? options.max_reverse_agreement_band_side
                                                                 : options.max_reverse_agreement;
    turn[k] = forward >= options.min_agreement && reverse <= max_reverse &&
              forward >= reverse + options.min_margin;
    if (std::getenv("SEAMNET_DEBUG_DIRECTIONS"))
      std::fprintf(stderr, "direction panel_%d [%.2f +%.2f] - panel_%d [%.2f +%.2f]: start to start %d, start to end %d%s\n",
                   s.panel_a, s.a.start_cm, s.a.length_cm, s.panel_b, s.b.start_cm, s.b.length_cm, forward, reverse,
                   turn[k] ? ": turned" : "");
  }
  int turned = 0;
  for (size_t k = 0; k < seams.size(); ++k)
    if (turn[k]) {
      seams[k].reversed = false;
      ++turned;
    }
  return turned;
}

int drop_disagreeing_seams(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries, double max_length_cm,
                           const DirectionOptions& options) {
  std::vector<bool> drop(seams.size(), false);
  for (size_t k = 0; k < seams.size(); ++k) {
    const Seam& s = seams[k];
    if (s.panel_a == s.panel_b || std::max(s.a.length_cm, s.b.length_cm) > max_length_cm) continue;
    drop[k] = junction_agreement(seams, k, s.reversed, boundaries, options) < 0 &&
              junction_agreement(seams, k, !s.reversed, boundaries, options) <= options.drop_max_other;
  }
  std::vector<Seam> kept;
  for (size_t k = 0; k < seams.size(); ++k)
    if (!drop[k]) kept.push_back(std::move(seams[k]));
  const int removed = static_cast<int>(seams.size() - kept.size());
  seams = std::move(kept);
  return removed;
}

int uncross_by_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const DirectionOptions& options) {
  int swapped = 0;
  for (size_t i = 0; i < seams.size(); ++i) {
    const int pa = seams[i].panel_a, pb = seams[i].panel_b;
    if (pa == pb || seams_between(seams, pa, pb) != 2) continue;
    size_t j = i + 1;
    while (j < seams.size() && !((seams[j].panel_a == pa && seams[j].panel_b == pb) ||
                                 (seams[j].panel_a == pb && seams[j].panel_b == pa)))
      ++j;
    if (j == seams.size()) continue;  // the pair's other seam came first: already decided
    const bool flipped = seams[j].panel_a != pa;
    if (flipped) seams[j] = flip_sides(seams[j]);
    Seam& s = seams[i];
    Seam& t = seams[j];
    const double longer = std::max(s.b.length_cm, t.b.length_cm);
    if (std::abs(s.b.length_cm - t.b.length_cm) > options.uncross_length_tolerance * longer) continue;
    const int as_sewn = junction_agreement(seams, i, s.reversed, boundaries, options) +
                        junction_agreement(seams, j, t.reversed, boundaries, options);
    std::swap(s.b, t.b);
    const int crossed = junction_agreement(seams, i, s.reversed, boundaries, options) +
                        junction_agreement(seams, j, t.reversed, boundaries, options);
    if (crossed >= options.uncross_min_agreement && crossed >= as_sewn + options.uncross_margin) {
      ++swapped;
    } else {
      std::swap(s.b, t.b);
      if (flipped) t = flip_sides(t);  // left as it was stored
    }
  }
  return swapped;
}

}  // namespace seamnet
