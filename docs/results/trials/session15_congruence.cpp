// Session 15 diagnostic (not part of the build): are the two sides of a ground-truth seam
// congruent by a rotation (proper) or only by a reflection (improper)? Counts per pair of panel
// names (left_/right_ and trailing digits dropped) and loop directions, over the seams between
// different panels whose sides are both ≥ 5 cm; |improper − proper| < 0.3 cm is "undecided".
//   g++ -std=c++17 -O2 -Iinclude -I/usr/include/eigen3 docs/results/trials/session15_congruence.cpp \
//       -o /tmp/congruence build/libseamnet_core.a && /tmp/congruence /tmp/gcd_val
// (/tmp/gcd_val: symlinks of the gcd val patterns, docs/RESULTS.md "Session 15").
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "seamnet/io/load.h"
#include "seamnet/seams/seam.h"

using namespace seamnet;

// RMS residual (cm) of the best rotation + translation of q onto p (2-D Procrustes).
double fit(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  Vec2 cp = Vec2::Zero(), cq = Vec2::Zero();
  for (size_t i = 0; i < p.size(); ++i) cp += p[i], cq += q[i];
  cp /= static_cast<double>(p.size());
  cq /= static_cast<double>(q.size());
  double pp = 0, qq = 0, dot = 0, crs = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 x = p[i] - cp, y = q[i] - cq;
    pp += x.squaredNorm();
    qq += y.squaredNorm();
    dot += y.dot(x);
    crs += y.x() * x.y() - y.y() * x.x();
  }
  return std::sqrt(std::max(0.0, pp + qq - 2 * std::sqrt(dot * dot + crs * crs)) / static_cast<double>(p.size()));
}

std::string base(std::string n) {
  for (const std::string w : {"left_", "right_"})
    if (auto i = n.find(w); i != std::string::npos) n.erase(i, w.size());
  while (!n.empty() && (std::isdigit(static_cast<unsigned char>(n.back())) || n.back() == '_')) n.pop_back();
  return n;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::map<std::string, int> counts;
  for (const auto& e : std::filesystem::directory_iterator(argv[1])) {
    if (e.path().extension() != ".json") continue;
    const Pattern p = load_pattern(e.path().string());
    const auto b = make_boundaries(p);
    for (const Seam& s : seams_from_stitches(p, b)) {
      if (s.panel_a == s.panel_b || s.a.length_cm < 5 || s.b.length_cm < 5) continue;
      std::vector<Vec2> pa, pb, mb;
      for (int i = 0; i < 24; ++i) {
        const double u = i / 23.0;
        pa.push_back(b[s.panel_a].point_at(s.a.start_cm + u * s.a.length_cm));
        pb.push_back(b[s.panel_b].point_at(s.partner_position(u, b[s.panel_b])));
        mb.emplace_back(-pb.back().x(), pb.back().y());
      }
      const double d = fit(pa, mb) - fit(pa, pb);
      std::string na = base(p.panels[s.panel_a].name), nb = base(p.panels[s.panel_b].name);
      if (nb < na) std::swap(na, nb);
      const bool same = b[s.panel_a].is_clockwise() == b[s.panel_b].is_clockwise();
      counts[std::string(same ? "same loops " : "opposite loops ") + na + " - " + nb +
             (std::abs(d) < 0.3 ? ": undecided" : d > 0 ? ": proper" : ": improper")]++;
    }
  }
  for (const auto& [k, v] : counts) std::cout << k << " " << v << "\n";
}
