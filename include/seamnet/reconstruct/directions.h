#pragma once
/// Seam directions from the junctions at their ends.
///
/// Two sides of a seam can be joined start to end (`Seam::reversed`, what reconstruction assumes:
/// two pieces laid face to face run their loops opposite ways along the seam) or start to start.
/// GarmentCode joins most seams the first way but a collar's turn-over sews its stand start to start
/// to the neckline (training split: 84 of 349 seams with a collar, and 5 of 5,668 others). The
/// junctions say which: where a seam side ends, the next seam along that loop goes to a third panel,
/// and the two ends that meet in the garment lead to the same panel, or to two panels sewn to each
/// other (a neckline's end at the shoulder leads to the back torso; the collar stand's matching end
/// leads to the back collar, itself sewn to the back torso). Scored on the training split's
/// ground-truth seams, picking the direction with more agreeing ends gets 84 of 84 start-to-start
/// collar seams and 5,663 of 5,668 others right; asking also for at least one agreeing end
/// start to start (orient_by_junctions) gets all 5,668.

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct DirectionOptions {
  /// Seam ends this close along a loop meet at a junction (cm).
  double junction_tol_cm = 1.5;
  /// A seam is turned when start to start has at least this agreement …
  int min_agreement = 1;
  /// … while start to end has at most this agreement …
  int max_reverse_agreement = -1;
  /// The same limit for seams between two bands (orient_by_junctions' `bands`): a collar stand's
  /// end on its back collar. Ground truth, first 300 training patterns: all 24 start-to-start
  /// collar–collar seams score (1, 0), all 113 start-to-end ones (0, 1).
  int max_reverse_agreement_bands = 0;
  /// The same limit for seams with a band on one side only (a collar on its neckline): a
  /// neckline whose centre-front seam was missed has no neighbour there, and start to end scores 0
  /// (rand_QRCFCEH8AY). gcd val ~ point F1 0.9603 → 0.9606 (−1 → 0), gc-mean 0.9626 → 0.9627
  /// (docs/RESULTS.md "Session 34").
  int max_reverse_agreement_band_side = 0;
  /// … and start to start beats it by at least this much.
  int min_margin = 1;
  /// drop_disagreeing_seams: a seam that disagrees as joined is dropped when the other way agrees at
  /// most this much.
  int drop_max_other = -1;
  /// uncross_by_junctions: the two seams' B sides may differ in length by this share of the longer …
  double uncross_length_tolerance = 0.1;
  /// … and the exchanged sides must agree with the junctions by at least this much more …
  int uncross_margin = 2;
  /// … and at least this much in all (a seam missed elsewhere makes the sides as sewn disagree
  /// without making the exchanged ones agree).
  int uncross_min_agreement = 1;
};

/// Agreement of seam `k`'s two ends with its neighbours when joined `reversed` (start to end) or
/// not: per end where both sides have a neighbouring seam (other than seam k, ending or starting
/// within the tolerance), +1 when the two neighbours' partners (other than the seam's own two
/// panels) share a panel or are sewn to each other by any seam, −1 when not; ends without a
/// neighbour on either side count 0.
int junction_agreement(const std::vector<Seam>& seams, size_t k, bool reversed, const std::vector<Boundary>& boundaries,
                       const DirectionOptions& options = {});

/// Turns to start-to-start the seams between two different panels whose ends agree that way
/// (junction_agreement ≥ `min_agreement`) and better than start to end (by `min_margin`): a seam is
/// never turned because its start-to-end reading disagrees (an open neckline's two collar fronts
/// are not sewn to each other at the centre front) without agreement the other way. Only seams that are the one seam of their panel pair, so a
/// seam reconstructed in pieces is never turned piece by piece. Knots are kept (they are measured in
/// the seam's direction). Returns the number of seams turned.
/// `bands` (per panel, may be empty): seams with both panels marked use
/// `max_reverse_agreement_bands`, seams with one `max_reverse_agreement_band_side`.
int orient_by_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                        const DirectionOptions& options = {}, const std::vector<bool>& bands = {});

/// Removes the seams between two different panels that disagree with their junctions either way
/// (junction_agreement < 0 start to end and start to start) and are at most `max_length_cm` long on
/// both sides: no ground-truth seam of the training split does. Returns the number removed.
int drop_disagreeing_seams(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries, double max_length_cm,
                           const DirectionOptions& options = {});

/// Two seams between one pair of panels (a skirt's two side seams, a cuff's two halves) can join
/// each side of A to the wrong side of B: both readings close a tube, and stage 2's maps of
/// symmetric pieces do not tell them apart. When the pair has exactly two seams whose B sides are
/// as long as each other (uncross_length_tolerance), their B sides are exchanged if that makes the
/// summed junction_agreement of the two (each in its own direction) larger by uncross_margin and
/// at least uncross_min_agreement. Knots, directions and confidences stay with the A sides (an
/// exchanged pair's second seam is stored from the first one's A panel). Returns the number of
/// pairs exchanged.
int uncross_by_junctions(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                         const DirectionOptions& options = {});

}  // namespace seamnet
