#include "seamnet/pattern/labels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "seamnet/core/error.h"

namespace seamnet {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool has(const std::string& s, const char* w) { return s.find(w) != std::string::npos; }

// Splits a name into tokens at '_', '-', ' ', '.' and digits.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool has_token(const std::vector<std::string>& t, const char* w) { return std::find(t.begin(), t.end(), w) != t.end(); }

// Left/right from the name: tokens "left"/"l", "right"/"r", or 2021 prefixes ("lfsleeve", "Lback").
int side_of(const std::string& raw) {
  std::string n = lower(raw);
  auto t = tokens(n);
  if (has(n, "left") || has_token(t, "l")) return -1;
  if (has(n, "right") || has_token(t, "r")) return +1;
  if (!raw.empty() && (raw[0] == 'L' || (n.size() > 2 && n[0] == 'l' && (n[1] == 'f' || n[1] == 'b')))) return -1;
  if (!raw.empty() && (raw[0] == 'R' || (n.size() > 2 && n[0] == 'r' && (n[1] == 'f' || n[1] == 'b')))) return +1;
  return 0;
}

// Front/back from the name: "front"/"f"/"ftorso", "back"/"b"/"btorso"; 0 when silent.
int front_of(const std::string& raw) {
  std::string n = lower(raw);
  auto t = tokens(n);
  if (has(n, "front") || has_token(t, "f") || has(n, "ftorso")) return +1;
  if (has(n, "back") || has_token(t, "b") || has(n, "btorso")) return -1;
  // 2021 sleeves: "lfsleeve", "rbsleeve".
  if (n.size() > 2 && (n[0] == 'l' || n[0] == 'r') && n[1] == 'f') return +1;
  if (n.size() > 2 && (n[0] == 'l' || n[0] == 'r') && n[1] == 'b') return -1;
  return 0;
}

bool pattern_has(const Pattern& p, const char* w) {
  for (const Panel& panel : p.panels)
    if (has(lower(panel.name), w)) return true;
  return false;
}

}  // namespace

const char* label_name(int label) {
  static const char* kNames[kNumLabels] = {"collar",          "waistband",        "left sleeve",
                                           "right sleeve",    "front bodice",     "back bodice",
                                           "front skirt",     "back skirt",       "left front pants",
                                           "right front pants", "left back pants", "right back pants"};
  return label >= 0 && label < kNumLabels ? kNames[label] : "unknown";
}

const char* label_key(int label) {
  static const char* kKeys[kNumLabels] = {"collar",  "waistband", "sleeve_l",   "sleeve_r",
                                          "bodice_f", "bodice_b", "skirt_f",    "skirt_b",
                                          "pants_lf", "pants_rf", "pants_lb",   "pants_rb"};
  return label >= 0 && label < kNumLabels ? kKeys[label] : "unknown";
}

std::array<uint8_t, 3> label_color(int label) {
  // Front and back, left and right of one region differ in hue, not only in shade.
  static const std::array<uint8_t, 3> kColors[kNumLabels] = {
      {{230, 159, 0}},   // collar: orange
      {{86, 180, 233}},  // waistband: sky blue
      {{0, 158, 115}},   // left sleeve: green
      {{180, 220, 60}},  // right sleeve: lime
      {{240, 228, 66}},  // front bodice: yellow
      {{200, 130, 60}},  // back bodice: brown
      {{204, 121, 167}}, // front skirt: pink
      {{120, 90, 200}},  // back skirt: violet
      {{0, 114, 178}},   // left front pants: blue
      {{90, 200, 200}},  // right front pants: teal
      {{213, 94, 0}},    // left back pants: vermilion
      {{240, 150, 150}}  // right back pants: salmon
  };
  if (label >= 0 && label < kNumLabels) return kColors[label];
  return {{200, 200, 200}};
}

int facing_sign(const Panel& panel) {
  // R·e_z = (R·e_x) × (R·e_y), read off the affine map to_3d.
  Vec3 o = panel.to_3d(Vec2(0, 0));
  Vec3 n = (panel.to_3d(Vec2(1, 0)) - o).cross(panel.to_3d(Vec2(0, 1)) - o);
  if (panel.signed_area() < 0) n = -n;
  if (n.z() > 0.3) return +1;
  if (n.z() < -0.3) return -1;
  return 0;
}

int label_from_name(const Pattern& pattern, int index) {
  const Panel& panel = pattern.panels.at(index);
  const std::string n = lower(panel.name);
  const int side = side_of(panel.name);
  const int front_name = front_of(panel.name);
  auto front_or_facing = [&]() {
    if (front_name != 0) return front_name;
    return facing_sign(panel);
  };
  using L = PanelLabel;
  auto as_int = [](L l) { return static_cast<int>(l); };

  if (has(n, "collar") || has(n, "hood") || has(n, "lapel")) return as_int(L::kCollar);
  if (n.rfind("wb", 0) == 0 || has(n, "waistband") || has(n, "belt")) return as_int(L::kWaistband);
  if (has(n, "sleeve") || n.rfind("sl_", 0) == 0) {
    if (side < 0) return as_int(L::kLeftSleeve);
    if (side > 0) return as_int(L::kRightSleeve);
    return kUnknownLabel;
  }
  if (has(n, "torso") || has(n, "bodice")) {
    int f = front_or_facing();
    if (f == 0) return kUnknownLabel;
    return as_int(f > 0 ? L::kFrontBodice : L::kBackBodice);
  }
  auto skirt_label = [&]() {
    int f = front_name;
    if (f == 0) {
      // A side panel (circle-skirt gores face sideways): the sign of its facing, however small,
      // and where that is exactly zero, which side of the body (z = 0) its centre sits on.
      Vec3 o = panel.to_3d(Vec2(0, 0));
      Vec3 nrm = (panel.to_3d(Vec2(1, 0)) - o).cross(panel.to_3d(Vec2(0, 1)) - o);
      if (panel.signed_area() < 0) nrm = -nrm;
      double z = nrm.z();
      if (std::abs(z) < 1e-6) {
        auto [lo, hi] = panel.bbox();
        z = panel.to_3d(0.5 * (lo + hi)).z();
      }
      f = z >= 0 ? +1 : -1;
    }
    return as_int(f > 0 ? L::kFrontSkirt : L::kBackSkirt);
  };
  const bool pants = has(n, "pant") || (pattern_has(pattern, "pant") && !has(n, "torso") && !has(n, "skirt")) ||
                     (!pattern_has(pattern, "sleeve") && !pattern_has(pattern, "skirt") && side != 0 &&
                      (has(n, "front") || has(n, "back")));
  if (pants) {
    int f = front_or_facing();
    if (side == 0 || f == 0) return kUnknownLabel;
    if (f > 0) return as_int(side < 0 ? L::kLeftFrontPants : L::kRightFrontPants);
    return as_int(side < 0 ? L::kLeftBackPants : L::kRightBackPants);
  }
  if (has(n, "skirt") || has(n, "godet")) return skirt_label();
  // 2021 generic names: "front"/"back" of a garment with sleeves is a bodice, otherwise a skirt;
  // "left"/"right" side panels of a skirt go by their facing.
  if (has(n, "front") || has(n, "back") || has(n, "left") || has(n, "right")) {
    if (pattern_has(pattern, "sleeve")) {
      int f = front_or_facing();
      if (f == 0) return kUnknownLabel;
      return as_int(f > 0 ? L::kFrontBodice : L::kBackBodice);
    }
    return skirt_label();
  }
  return kUnknownLabel;
}

std::vector<int> decode_labels(const std::vector<std::vector<float>>& probabilities, const std::vector<int>& group) {
  SEAMNET_CHECK(probabilities.size() == group.size(),
                "decode_labels: " << probabilities.size() << " probability rows for " << group.size() << " panels");
  const size_t n = group.size();
  std::vector<int> labels(n, kUnknownLabel);
  std::map<int, std::vector<size_t>> members;
  for (size_t i = 0; i < n; ++i) members[group[i]].push_back(i);
  for (const auto& [g, idx] : members) {
    const size_t classes = probabilities[idx[0]].size();
    SEAMNET_CHECK(classes > 0, "decode_labels: panel " << idx[0] << " has no label probabilities");
    std::vector<double> mean(classes, 0.0);
    for (size_t i : idx) {
      SEAMNET_CHECK(probabilities[i].size() == classes,
                    "decode_labels: panel " << i << " has " << probabilities[i].size() << " probabilities, expected "
                                            << classes);
      for (size_t c = 0; c < classes; ++c) mean[c] += probabilities[i][c] / static_cast<double>(idx.size());
    }
    // Quotas by largest remainder.
    const double k = static_cast<double>(idx.size());
    std::vector<int> quota(classes, 0);
    int placed = 0;
    std::vector<std::pair<double, size_t>> remainder;
    for (size_t c = 0; c < classes; ++c) {
      const double share = k * mean[c];
      quota[c] = static_cast<int>(std::floor(share + 1e-9));
      placed += quota[c];
      remainder.emplace_back(share - quota[c], c);
    }
    std::stable_sort(remainder.begin(), remainder.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t r = 0; placed < static_cast<int>(idx.size()) && r < remainder.size(); ++r, ++placed)
      ++quota[remainder[r].second];
    // Hand the quotas to panels, most probable (panel, label) first.
    std::vector<std::tuple<float, size_t, size_t>> offers;  // (p, panel, label)
    for (size_t i : idx)
      for (size_t c = 0; c < classes; ++c) offers.emplace_back(probabilities[i][c], i, c);
    std::stable_sort(offers.begin(), offers.end(),
                     [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
    for (const auto& [p, i, c] : offers)
      if (labels[i] == kUnknownLabel && quota[c] > 0) {
        labels[i] = static_cast<int>(c);
        --quota[c];
      }
  }
  return labels;
}

}  // namespace seamnet
