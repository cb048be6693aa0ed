#pragma once
/// Proportional rings: the short "tail" seams where two seams around one opening meet off-corner.
///
/// A sleeve cap (front half H1 + back half H2) is sewn into an armhole (front torso T1 + back torso
/// T2) as one ring: GarmentCode maps the whole armhole onto the whole cap with one gathering ratio
/// g, so the point where the torsos meet (the shoulder) does not land where the sleeve halves meet
/// (the cap top). The last δ/g of T1's armhole is then sewn to the first δ of H2's cap, with
///   g = (|H1| + |H2|) / (|T1| + |T2|),   δ = g·|T1| − |H1|
/// (gcd val: 116 of 205 armholes have such a tail, 0.3–2.4 cm long, and g is the same on all three
/// seams to 0.01). Stage 2 cannot see a stretch that short; it sews T1 whole to H1 and H2 whole to
/// T2, and the pair (T1, H2) goes missing. `split_ring_tails` finds such rings among finished seams
/// and cuts the tail out.

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct RingTailOptions {
  /// Seam ends this close along a loop meet at a junction (cm).
  double junction_tol_cm = 1.5;
  /// Only tails with both sides in this range are cut (cm): shorter is within sampling noise,
  /// longer is more than GarmentCode's offsets ever give and more likely a wrong prediction.
  double min_tail_cm = 0.2;
  double max_tail_cm = 2.5;
};

/// Finds rings of four panels with seams S1: T1–H1 and S2: T2–H2, T1 ≠ T2 panels of the opening
/// (`opening[i]`: torsos) and H1 ≠ H2 panels of the insert (`insert[i]`: sleeve halves), that meet at
/// a junction where a T1–T2 seam and an H1–H2 seam also end, and moves the length mismatch δ above
/// into a tail seam T1–H2 (or H1–T2 when δ < 0), trimming S1 and S2 at the junction. Where both
/// ends of a ring are junctions, the tail goes to the one whose H1–H2 seam is longer (GarmentCode:
/// the cap top, where the over-arm seam ends, not the underarm). Each seam takes part in one ring
/// at most; trimmed seams get linear knots; tails are appended (call classify_seams after).
/// Returns the number of tails added.
int split_ring_tails(std::vector<Seam>& seams, const std::vector<bool>& opening, const std::vector<bool>& insert,
                     const std::vector<Boundary>& boundaries, const RingTailOptions& options = {});

struct JunctionClosureOptions {
  /// Seam ends and vertices this close along a loop are one point (cm).
  double junction_tol_cm = 1.5;
  /// The two edges must agree in length to this ratio (longer / shorter) …
  double max_length_ratio = 1.05;
  /// … or to this many cm.
  double length_tol_cm = 0.3;
  /// An edge counts as free when existing seams cover less than this share of it.
  double max_sewn_share = 0.25;
  /// Band ends are short: each edge at most this share of the band's seams S1 and S2 (a hood's
  /// face opening, as long as its neckline or longer, stays open).
  double max_edge_share = 1.6;
  /// An edge sewn only by seams that lie on it and join its panel to a copy of that panel drawn
  /// the same way (same edge count and loop direction, perimeters within copy_tolerance) and sewn
  /// to it more than once is taken as free, and those seams are removed: a collar's two front halves sewn to each other at both
  /// ends as if they were a cuff's tube, where the junction of shoulder and neckline seams says
  /// the end at the shoulder meets the back half. (A tube joins halves drawn opposite ways, a
  /// front and a back; only for loops that tell, GarmentCode JSON.)
  bool displace_copies = true;
  double copy_tolerance = 0.002;
};

/// Closes bands at their junctions. Where two pieces of an opening (T1, T2: front and back torso,
/// sleeve halves, skirt front and back) are sewn to each other by a seam S3 whose end is also
/// where S1: T1–H1 and S2: T2–H2 end, the band's two pieces H1 and H2 (collar halves, cuff
/// halves, waistband front and back) must be sewn to each other there too: the edge of H1 that
/// leaves the junction away from S1 is sewn to the edge of H2 that leaves it away from S2, from
/// the junction on, when both edges are free and equally long. Stage 2 misses most of these short
/// band ends (gcd val: collar, cuff and waistband halves are the most missed pairs after the
/// armhole tails). With `displace_copies`, an edge sewn only to a same-way copy of its own panel
/// (JunctionClosureOptions) counts as free and those seams are removed. Returns the number of
/// seams added (appended) plus those removed (call classify_seams after when it is not 0).
int close_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                    const JunctionClosureOptions& options = {});

}  // namespace seamnet
