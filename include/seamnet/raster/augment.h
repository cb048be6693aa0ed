#pragma once
/// Seeded augmentations of a whole garment, applied to its canonical boundaries before
/// rasterisation (so images, descriptors, segments and pair features all see the same garment).
///
/// Rotation, mirroring and scale act on every panel alike, as if the garment's pattern sheet had
/// been turned, flipped or printed at another scale; relative orientations between panels (θ of the
/// pair features) survive rotation and change sign under mirroring. Jitter moves every piece
/// junction of every panel independently. Each augmentation has its own flag; nothing happens
/// unless one is set. Ground-truth intervals follow the geometry through the pieces' stored ranges.

#include <cstdint>
#include <vector>

#include "seamnet/raster/canonical.h"

namespace seamnet::raster {

struct AugmentOptions {
  bool rotate = false;
  double max_rotation_deg = 180.0;  ///< angle uniform in [−max, max]
  bool mirror = false;              ///< x ↦ −x with probability ½
  /// Probability that a panel is mirrored on its own (x ↦ −x about itself), drawn per panel after
  /// the garment-wide transform. The draw is keyed by the panel's shape (rounded length and area),
  /// so a left and right mirror twin flip together: this imitates a pattern whose backs (or fronts,
  /// or sleeve halves) are drawn as seen from the other side, the way other CAD conventions and
  /// the 2021 GarmentCode templates draw them.
  double mirror_each = 0.0;
  bool scale = false;
  double max_scale_change = 0.1;    ///< factor uniform in [1 − c, 1 + c]
  bool jitter = false;
  double jitter_cm = 0.1;           ///< σ of the Gaussian junction offsets
  uint64_t seed = 0;

  bool any() const { return rotate || mirror || scale || jitter || mirror_each > 0; }
};

/// What was drawn (for logs and tests).
struct AugmentDraw {
  double angle_rad = 0;
  bool mirrored = false;
  double scale = 1;
  int panels_mirrored = 0;  ///< panels flipped by mirror_each
};

/// Applies the augmentations to all panels of one garment. Each panel's jitter is seeded by
/// `seed` and the panel's own geometry (length, area, piece count), never by its index, so a
/// garment with its panels listed in another order gets the same augmented panels. Returns what
/// was drawn.
AugmentDraw augment_garment(std::vector<CanonicalBoundary>& panels, const AugmentOptions& options);

}  // namespace seamnet::raster
