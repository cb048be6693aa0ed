#pragma once
/// The paper's 12 semantic panel labels (§4.2.3) and the ground-truth rules that derive them from
/// GarmentCode panel names (documented as a table in docs/ARCHITECTURE.md).
///
/// Ground truth only: names are never shown to a network.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "seamnet/pattern/pattern.h"

namespace seamnet {

enum class PanelLabel : int {
  kCollar = 0,
  kWaistband,
  kLeftSleeve,
  kRightSleeve,
  kFrontBodice,
  kBackBodice,
  kFrontSkirt,
  kBackSkirt,
  kLeftFrontPants,
  kRightFrontPants,
  kLeftBackPants,
  kRightBackPants,
};
constexpr int kNumLabels = 12;
constexpr int kUnknownLabel = -1;

/// "collar", "waistband", "left sleeve", … ; "unknown" for −1.
const char* label_name(int label);
/// Short machine name: "collar", "waistband", "sleeve_l", …
const char* label_key(int label);
/// Display colour (RGB) for renders and legends.
std::array<uint8_t, 3> label_color(int label);

/// Which way the panel faces in 3D: +1 front (towards +z, GarmentCode's body faces +z), −1 back,
/// 0 when it faces sideways (|n_z| < 0.3). Uses the loop orientation to pick the outward normal:
/// n = ±R·e_z, + for counter-clockwise loops.
int facing_sign(const Panel& panel);

/// Ground-truth label of panel `index` from its name (and, where the name is silent about
/// front/back, its 3D facing). kUnknownLabel when no rule applies.
int label_from_name(const Pattern& pattern, int index);

/// Labels from per-panel label probabilities (probabilities[i][c], rows summing to 1), deciding
/// interchangeable panels together (group ids as from raster::interchangeable_panels). Identical
/// panels get identical probabilities, so per-panel argmax would call both cuffs of a shirt
/// "left sleeve"; instead each group of k panels gets its labels in proportion to the group's
/// mean probabilities: quota ⌊k·p̄_c⌋ per label, the remaining places to the largest remainders
/// k·p̄_c − ⌊k·p̄_c⌋ (ties: the lower label), so two cuffs at p̄ ≈ (½ left, ½ right) become one left
/// and one right. Within a group the labels go to panels by their own probabilities (largest
/// first). A group of one is plain argmax. Throws seamnet::Error on mismatched sizes.
std::vector<int> decode_labels(const std::vector<std::vector<float>>& probabilities, const std::vector<int>& group);

}  // namespace seamnet
