#pragma once
/// Everything the two networks see of one garment, and the ground truth they are trained on, built
/// from a Pattern in one call. This is the one place where the hard rule is enforced: the inputs
/// are computed from the canonical boundaries only (canonical.h), never from stitches, names,
/// `label` fields, 3D placement, panel order or split vertices; the targets are computed from the
/// stitches and names separately and never flow into the inputs.
///
/// Inputs per panel: the kNumChannels images, the five descriptors and S boundary samples
/// (panel_raster.h); per ordered panel pair: the explicit pair features (pair_features.h).
/// Targets: labels (label_from_name), the connectivity matrix and, per ordered pair (A, B) with a
/// seam, the canonical intervals of A's boundary sewn to B (seams_from_stitches) — drawn as images
/// by draw_intervals, or as S-sample masks by sample_mask.

#include <cstdint>
#include <vector>

#include "seamnet/features/pair_features.h"
#include "seamnet/features/segments.h"
#include "seamnet/raster/augment.h"
#include "seamnet/raster/canonical.h"
#include "seamnet/raster/panel_raster.h"
#include "seamnet/seams/seam.h"

namespace seamnet::raster {

struct GarmentInputOptions {
  RasterOptions raster;
  CanonOptions canon;
  features::SimilarityOptions similarity;
  AugmentOptions augment;
  SeamOptions seams;
  /// Compute the targets (needs stitches; a pattern without them gets empty seams).
  bool targets = true;
};

struct PanelInput {
  CanonicalBoundary boundary;
  PanelRaster raster;
  std::vector<features::Segment> segments;
};

/// The stretches of panel `panel`'s boundary sewn to `partner` (canonical intervals on `panel`).
/// panel == partner: a self seam (dart), both of its sides.
struct SeamTarget {
  int panel = -1;
  int partner = -1;
  std::vector<BoundaryInterval> intervals;
};

struct GarmentTargets {
  std::vector<int> labels;            ///< #N, kUnknownLabel where no rule applies
  std::vector<uint8_t> connectivity;  ///< #N·N symmetric, 1 where a seam joins panels i ≠ j; diagonal 0
  std::vector<SeamTarget> seams;      ///< sorted by (panel, partner)
};

struct GarmentInput {
  std::vector<PanelInput> panels;               ///< in pattern order
  double uniform_scale_px_per_cm = 0;
  std::vector<features::PairFeature> pairs;     ///< #N·N, (i, j) = pair_feature(i, j)
  GarmentTargets targets;
  AugmentDraw augmentation;

  int panel_count() const { return static_cast<int>(panels.size()); }
  const features::PairFeature& pair(int i, int j) const { return pairs[static_cast<size_t>(i) * panels.size() + j]; }
};

/// Builds inputs and (optionally) targets. Throws seamnet::Error on degenerate panels.
GarmentInput build_garment_input(const Pattern& pattern, const GarmentInputOptions& options = {});
/// The same with the ground-truth seams given (stored-loop intervals of `pattern`'s panels) instead
/// of read from its stitches: for training copies whose pieces were cut apart (cut_panels,
/// pattern/halves.h), which GarmentCode stitches of whole edges cannot describe.
GarmentInput build_garment_input(const Pattern& pattern, const std::vector<Seam>& seams,
                                 const GarmentInputOptions& options = {});

/// Seam indicator image of one target: #R·R, 1 on A's boundary pixels sewn to B.
std::vector<uint8_t> seam_image(const GarmentInput& input, const SeamTarget& target);

/// Interchangeable panels: panels of one garment whose inputs are identical — the same images
/// (every channel, bit for bit) and the same descriptors (within 1e-6 relative). Their pair
/// features to every other panel are then identical too, so no permutation-equivariant model can
/// tell them apart: the two cuffs of a symmetric shirt, the equal gores of a flared skirt. Which
/// of them the ground truth calls "left" (or which gore it sews to which) is a file artefact.
/// Returns a group id per panel: 0, 1, … in order of first appearance; singletons get their own id.
std::vector<int> interchangeable_panels(const GarmentInput& input);
/// Descriptor equality used by interchangeable_panels (relative 1e-6, per value).
bool same_descriptors(const float* a, const float* b, int n);

}  // namespace seamnet::raster
