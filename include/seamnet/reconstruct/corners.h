#pragma once
/// Seam sides that stop short of a corner, or run past one, moved onto it where the lengths ask
/// for it.
///
/// A seam map read at 64 px fades a few samples before the corner where a seam really ends, or
/// bleeds a few samples past it round the corner, and snapping (ReconstructOptions::snap_corner_cm,
/// 1.5 cm) only catches the nearest. A side 3–4 cm off costs the whole seam at the metric's 2 cm
/// tolerance: its points are spread over a stretch 10 % too short or too long (a back's centre
/// seam at 40.4 cm against its partner's 44.3, rand_X89M10INII: point F1 0.996 → 0.816).
///
/// `extend_to_corners` takes each seam between two panels whose correspondence is one linear
/// piece and whose sides differ in length by at least `min_difference` (of the longer). An end of
/// the shorter side is moved outward onto the next corner beyond it, or an end of the longer side
/// inward onto the next corner inside it, when
/// - the end of the other side that it meets is at a corner (within `at_corner_cm`) and this end
///   is not;
/// - that corner lies at most `max_cm` and `max_fraction` of the shorter side's length away, and
///   (carried on) on a stretch no other seam sews;
/// - the side is then at most `max_excess` (plus `at_corner_cm`) longer (carried on) or shorter
///   (pulled back) than the other.
/// Of the candidate moves the one that brings the lengths closest goes first; then one more if it
/// still qualifies. Returns the number of ends moved (call classify_seams after).

#include <vector>

#include "seamnet/geometry/boundary.h"
#include "seamnet/reconstruct/directions.h"
#include "seamnet/reconstruct/reconstruct.h"
#include "seamnet/seams/seam.h"

namespace seamnet {

struct CornerExtensionOptions {
  double max_cm = 5.0;
  double max_fraction = 0.15;
  double at_corner_cm = 0.5;
  double min_difference = 0.015;
  double max_excess = 0.02;
};

/// `corners[p]`: positions (panel p's stored loop, cm) of its corners.
int extend_to_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<std::vector<double>>& corners, const CornerExtensionOptions& options = {});

struct JunctionShareOptions {
  /// Sides closer than this (cm) at their ends meet there; a junction this close to a corner is at it.
  double touch_cm = 0.5;
  /// The junction moves at most this share of the two sides' stretch, and at least `min_move_cm`.
  double max_share = 0.25;
  double min_move_cm = 0.5;
};

/// One stretch of a panel sewn to two halves of one piece — a skirt's waist to a front bodice cut
/// as two halves, a waistband to them — is shared out in proportion to the halves' lengths, so both
/// are gathered alike. The maps put the junction near the stretch's middle, where the halves are
/// alike; an asymmetric bodice's halves are not (36.2 and 23.0 cm on 86.4 cm of waist, read 43.7 +
/// 42.7, sewn 53.9 + 32.5: rand_BV4PVEIWGH).
///
/// For each two seams between different panels with one linear piece each whose sides on a panel W
/// meet (within `touch_cm`) away from W's corners, with no corner of W inside the two sides, whose
/// partners are two panels of one label (`labels`) sewn to each other: the junction moves so the
/// two sides on W are as long as the stretch times each partner side's share of their sum — when
/// that moves it at least `min_move_cm` and at most `max_share` of the stretch. Returns the number
/// of junctions moved.
int share_junctions_by_length(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                              const std::vector<std::vector<double>>& corners, const std::vector<int>& labels,
                              const JunctionShareOptions& options = {});

struct SharpCornerOptions {
  /// An end moves onto a sharp corner at most this far (cm) and this share of its side away.
  double max_cm = 4.5;
  double max_fraction = 0.15;
  /// Ends this close (cm) to a corner are at it.
  double at_corner_cm = 0.5;
  /// The seam's gathering (longer side / shorter) after the move is at most this.
  double max_gathering = 1.25;
  /// Self-stitches too (a dart's leg).
  bool self_seams = true;
};

/// Seam sides that run round a sharp corner by a few cm, or stop a few cm short of one, moved onto
/// it where the end they meet on the other side is at a corner — whatever the two lengths then
/// are. A map read at 64 px bleeds a pixel or two (2–4 cm on a skirt) round the corner where a
/// skirt's waist meets its side seam; and a skirt is often gathered onto its waistband, so
/// `extend_to_corners`, which asks the lengths to agree, leaves it (a skirt's waist read 45.1 cm
/// against its waistband's 45.2, where it is 42.2 cm corner to corner: rand_5FGHQVYZPU).
///
/// For each seam between two panels whose correspondence is one linear piece, each end of each
/// side that is not at a corner (`corners[p]`) but meets a corner of the other side: when the
/// nearest corner inside the side (the side ran past it) or outside it (stopped short, and the
/// stretch up to it is free) is one of `sharp[p]` and within reach, the end moves onto it, the
/// nearer of the two first. Returns the number of ends moved (call classify_seams after).
int snap_to_sharp_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                          const std::vector<std::vector<double>>& corners, const std::vector<std::vector<double>>& sharp,
                          const SharpCornerOptions& options = {});

struct CornerTrimOptions {
  /// An end moves inward onto a sharp corner at most this share of its side away.
  double max_fraction = 0.35;
  /// Ends this close (cm) to a corner are at it.
  double at_corner_cm = 0.5;
  /// The seam's two lengths differ more than this factor before …
  double min_ratio = 1.1;
  /// … and at most this after.
  double max_ratio = 1.03;
  /// Sides whose lengths already agree (within `min_ratio`) are trimmed too when every end that is
  /// not at a corner has a sharp corner inside it within `bleed_max_cm` and `bleed_max_fraction`
  /// of its side: the sides bled round their corners (a circle skirt's side seam read 36.2 cm on
  /// both panels, 2 cm round the waist's corner and 2.5 round the hem's, where it is 31.9:
  /// rand_OBAJBSIO0U).
  bool trim_agreeing_bleeds = true;
  double bleed_max_cm = 4.5;
  double bleed_max_fraction = 0.3;
  /// Self-stitches too (a dart's leg read 5.4 cm on past the waist's corner: gc_s1234_00125).
  bool self_seams = true;
};

/// Seam sides that both run on round sharp corners, each past its own, trimmed back to them when
/// the trimmed lengths then agree: a circle skirt's side seam read 40.3 cm on the back (11 cm
/// round the hem's corner, its map's weak tail joined across the corner) against 33.1 cm on the
/// front (2 cm round each corner), where each is 29.2 cm corner to corner (rand_VBD3L6KDI1).
/// `snap_to_sharp_corners` needs one end already at a corner; here neither is.
///
/// For each seam whose correspondence is one linear piece and whose lengths differ by more than
/// `min_ratio`: each end of each side may stay or move inward onto the nearest of `sharp[p]`
/// within `max_fraction` of the side. Of the choices that move an end and leave every end of both
/// sides at a corner (`corners[p]`), the one whose lengths agree best is taken when they agree
/// within `max_ratio`. With `trim_agreeing_bleeds`, seams whose lengths already agree are taken
/// too, no end moving further than the bleed's reach; with `self_seams`, self-stitches too.
/// Returns the number of seams trimmed.
int trim_to_agreeing_corners(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                             const std::vector<std::vector<double>>& corners,
                             const std::vector<std::vector<double>>& sharp, const CornerTrimOptions& options = {});

struct VertexAlignOptions {
  /// A vertex of one side is matched to a vertex of the other when the seam's linear
  /// correspondence puts it at most this far (cm) …
  double max_cm = 4.0;
  /// … and this share of the shorter side from it.
  double max_fraction = 0.1;
  /// Vertices this close (cm) to a side's end are that end, not inside it.
  double end_cm = 1.0;
  /// Each matched piece keeps its two lengths within this ratio of the seam's own gathering.
  double max_piece_ratio = 1.5;
  /// Sides with more interior vertices than one per this many cm are left (an outline read as a
  /// polyline: its vertices mark nothing).
  double min_spacing_cm = 8.0;
};

/// A seam between two panels whose sides each cross vertices of their outline (the hip point of a
/// trouser's side seam, where its straight leg meets the curve over the hip) is sewn vertex to
/// vertex, as GarmentCode sews it edge by edge and a sewer matches the points a pattern marks:
/// the linear correspondence of a side 94 cm long against one 97 cm long misses the hip point by
/// 1.8 cm, and the whole curve above it by more than the metric's 2 cm.
///
/// For each seam between two panels whose correspondence is one linear piece, the interior
/// vertices of side A (`vertices[p]`, stored-loop positions) are matched in order to those of
/// side B where the linear correspondence puts them within `max_cm` and `max_fraction` of the
/// shorter side, each the other's only vertex in reach, in order on both sides; the matched pairs
/// become knots. A side with vertices closer than `min_spacing_cm` on average is left.
/// The sides themselves do not move. Returns the number of seams given knots.
int align_at_vertices(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<std::vector<double>>& vertices, const VertexAlignOptions& options = {});

struct CollarUngatherOptions {
  /// Seams whose longer side exceeds the shorter by more than this share are ungathered.
  double min_gathering = 0.03;
  /// At most this much is added to the shorter side (cm, and share of the longer side).
  double max_cm = 8.0;
  double max_fraction = 0.25;
  /// Ends this close to a corner are at it (cm); the moved end must land this close to one.
  double at_corner_cm = 0.5;
  /// A neighbouring seam keeps at least this much of the side it gives up (cm).
  double min_left_cm = 2.0;
  /// Where the shorter side is the whole edge and the longer ran past a vertex, the longer is
  /// pulled back onto that vertex instead.
  bool pull_back = true;
  /// … and where no vertex is in reach of the end that runs past, by the excess alone when the
  /// side's other end is at a corner.
  bool pull_back_by_length = true;
  /// The stretch pulled back from goes to the seam that ends (or starts) within junction_tol_cm
  /// of it, on both its sides, where its partner's stretch is free.
  bool give_back = true;
  double junction_tol_cm = 1.5;
};

/// `corners[p]` tell whether a side runs corner to corner; a moved end lands on one of
/// `vertices[p]` (corners and gentler vertices: a neckline meets a V-neck's centre front at a turn
/// of a few degrees). Collar seams are sewn ungathered (GarmentCode never gathers a collar or hood seam: 1,483 of
/// 1,483 in the corpus, docs/RESULTS.md "Session 27"). A seam between a collar (`collar[p]`) and
/// another panel whose longer side runs corner to corner and whose shorter side is more than
/// `min_gathering` shorter and stops short of a corner at one end is carried on there, by the
/// length it lacks, onto a vertex — the neckline's end that the centre-front or shoulder seam
/// took (or, with `pull_back`, where the shorter side runs corner to corner and the longer one
/// ran past a vertex by the excess, the longer is pulled back onto it, and with `give_back` the
/// seam that ended there gets the stretch). Neighbouring seams that sewed a stretch given to the
/// collar seam lose it at their end; their partner side loses as much at the end that meets it,
/// but never gets shorter than the side that is left (a neighbour that ran past the corner on one
/// side only was gathered by it). Returns the number of seams changed (call classify_seams after).
int ungather_collar_seams(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                          const std::vector<std::vector<double>>& corners,
                          const std::vector<std::vector<double>>& vertices, const std::vector<bool>& collar,
                          const CollarUngatherOptions& options = {});

struct AlikeCentreOptions {
  /// The pair's stage-1 probability must be at least this.
  double min_pair_probability = 0.9;
  /// A sample of the pair's map is lit at this value …
  double threshold = 0.5;
  /// … and an edge is lit when at least this share of its samples are, on each panel.
  double min_lit_share = 0.6;
  /// The two edges' lengths differ by at most this share of the longer.
  double max_length_mismatch = 0.05;
  /// An edge is free when the seams cover at most this share of it.
  double max_sewn_share = 0.1;
  /// Edges shorter than this (cm) are not sewn.
  double min_edge_cm = 0.5;
  /// Two panels are alike when their perimeters and areas agree to this share.
  double max_size_mismatch = 0.01;
  /// Where the junctions disagree, a tip seam moved to the centre's edge (see sew_alike_centres);
  /// the tip seam's side may run this far (cm) beyond its edge.
  bool move_tips = true;
  double tip_tol_cm = 0.5;
  /// Where each of the two has its lit edges sewn to a third panel that sews it twice, those
  /// seams exchanged for centre seams (see sew_alike_centres).
  bool exchange_doubled = true;
};

/// Two alike panels (equal perimeter and area: a collar's two back halves, a bodice's two front
/// halves) are sewn along the centre line between them, each along an edge the same length, and
/// nothing else of theirs is sewn to the other. For two eligible alike panels not yet sewn to each
/// other whose pair is sure (stage 1) and whose map (`evidence`, read before the exclusive step:
/// two collar backs' maps light both their tips, and each front tip is taken by its collar front)
/// lights an edge (corner to corner) on each:
/// - where a lit edge of each is free, the two are sewn there (the pair of such edges lit the
///   most), from each point to its mirror point: start to end where the two loops run the same way
///   round (areas of one sign), else start to start;
/// - where that direction agrees worse with the junctions at its ends than the other
///   (junction_agreement), the pieces around were read alike where they are each other's mirror
///   images (a symmetric collar back's front tip sewn at its centre end, which no outline tells
///   apart): with `move_tips`, on the panel whose tip seam suits the free edge better by the
///   torsos two junctions away, that seam moves there and the centre takes its edge; else nothing
///   is sewn;
/// - where neither has a free lit edge but each is sewn twice, on two lit edges, to a third panel
///   (a collar's ring front–back–back–front read as two tubes), those four seams are sewn again as
///   the ring (`exchange_doubled`) when the third panels are alike and eligible, their own pair is
///   sure and lights a side of those seams on each, and the junctions agree with both centres.
/// `eligible[p]`: the panels this applies to (collars and bodices). `areas[p]`: each panel's area
/// (cm², either sign). Returns the number of seams added (call classify_seams after).
int sew_alike_centres(std::vector<Seam>& seams, const std::vector<Boundary>& boundaries,
                      const std::vector<double>& areas, const std::vector<std::vector<double>>& corners,
                      const std::vector<PairEvidence>& evidence, const std::vector<bool>& eligible,
                      const AlikeCentreOptions& options = {}, const DirectionOptions& directions = {});

}  // namespace seamnet
