#include "seamnet/raster/augment.h"

#include <cmath>
#include <cstring>

namespace seamnet::raster {
namespace {

// A key from the panel's geometry, so that jitter does not depend on where the panel sits in the
// file (the networks must not see panel order, not even through noise).
uint64_t content_key(const CanonicalBoundary& b) {
  uint64_t k = 0;
  for (double v : {b.length(), b.signed_area(), static_cast<double>(b.piece_count())}) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    k = mix_seed(k, bits);
  }
  return k;
}

// A key from the panel's shape only, rounded, so that mirror twins (equal length and area up to
// rounding noise) draw the same number. The rounding grid is coarse against float noise and fine
// against real differences between panels (0.01 cm, 0.1 cm²).
uint64_t shape_key(const CanonicalBoundary& b) {
  const auto length = static_cast<int64_t>(std::llround(b.length() * 100.0));
  const auto area = static_cast<int64_t>(std::llround(std::fabs(b.signed_area()) * 10.0));
  return mix_seed(static_cast<uint64_t>(length), static_cast<uint64_t>(area));
}

}  // namespace

AugmentDraw augment_garment(std::vector<CanonicalBoundary>& panels, const AugmentOptions& o) {
  AugmentDraw d;
  if (!o.any()) return d;
  constexpr double kPi = 3.14159265358979323846;
  // One stream for the garment-wide draws, always consumed in the same order so that switching one
  // augmentation on does not change what the others draw.
  SplitMix rng(mix_seed(o.seed, 0x5EA));
  double u_angle = rng.uniform(), u_mirror = rng.uniform(), u_scale = rng.uniform();
  if (o.rotate) d.angle_rad = (2 * u_angle - 1) * o.max_rotation_deg * kPi / 180.0;
  if (o.mirror) d.mirrored = u_mirror < 0.5;
  if (o.scale) d.scale = 1 + (2 * u_scale - 1) * o.max_scale_change;
  const bool affine = d.angle_rad != 0 || d.mirrored || d.scale != 1;
  for (size_t i = 0; i < panels.size(); ++i) {
    if (affine) panels[i] = panels[i].transformed(d.scale, d.angle_rad, d.mirrored);
    if (o.mirror_each > 0) {
      SplitMix panel_rng(mix_seed(mix_seed(o.seed, 0x3A1F), shape_key(panels[i])));
      if (panel_rng.uniform() < o.mirror_each) {
        panels[i] = panels[i].transformed(1.0, 0.0, true);
        ++d.panels_mirrored;
      }
    }
    if (o.jitter && o.jitter_cm > 0) panels[i] = panels[i].jittered(o.jitter_cm, mix_seed(o.seed, content_key(panels[i])));
  }
  return d;
}

}  // namespace seamnet::raster
