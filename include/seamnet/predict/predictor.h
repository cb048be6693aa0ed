#pragma once
/// The whole pipeline for one pattern (paper Fig. 2): canonical boundaries and rasters → stage 1
/// (labels, connectivity) → candidate graph → stage 2 (seam maps) → reconstruction (seams).
///
///  1. build_garment_input with the raster/canonical options stored in the model (no targets).
///  2. TopologyNet on the full graph: label probabilities p_i, connection probabilities c_ij.
///  3. Candidate ordered pairs: (i, j) and (j, i) for every i < j with c_ij ≥ the connectivity
///     threshold (0.25 by default, or the model's THR from validation) whose labels are plausibly
///     a pair of kinds ever sewn (label_pair_plausibility), and every self pair (i, i).
///  4. SeamNet with p_i as the semantics: one map per candidate pair on panel i's boundary.
///  5. Evidence per unordered pair: the map of (a, b) read at a's S boundary samples, the map of
///     (b, a) at b's, at the samples' stored-loop positions (reconstruct.h); c_ab as the pair
///     probability; self pairs only when confident (self_pair_min_confidence); identical panels
///     sewn among themselves made a ring (ring_interchangeable); claims of twin partners on one
///     stretch decided by length (resolve_twins); then, per panel and sample, only the strongest
///     map keeps its value, both sides of a pair kept consistent (exclusive_samples,
///     consistent_rounds). reconstruct_seams turns it into seams.
/// Nothing but the panels' geometry is read: names, stitches, labels and placement of the input
/// never reach the networks (build_garment_input enforces it).

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "seamnet/nn/seam_net.h"
#include "seamnet/pattern/halves.h"
#include "seamnet/nn/topology_net.h"
#include "seamnet/raster/garment_input.h"
#include "seamnet/reconstruct/corners.h"
#include "seamnet/reconstruct/directions.h"
#include "seamnet/reconstruct/insert.h"
#include "seamnet/reconstruct/reconstruct.h"
#include "seamnet/reconstruct/ring_tails.h"
#include "seamnet/reconstruct/symmetry.h"
#include "seamnet/reconstruct/tiers.h"

namespace seamnet {

/// Settings of resolve_twin_claims (chosen on gcd val, docs/RESULTS.md "Session 7: twin claims decided by length").
struct TwinOptions {
  /// Two panels are twins when their perimeters and their areas each agree within this share.
  double tolerance = 0.03;
  /// A claim on the shared panel overlaps when at least this share of the smaller claim's
  /// on-samples (value ≥ ½) is also on in the other.
  double min_overlap = 0.5;
  /// The winner's relative length mismatch must be at most `exact`, the loser's at least
  /// `margin` larger; otherwise the claim stays undecided (exclusive samples split it as before).
  double exact = 0.004;
  double margin = 0.005;
  /// When the sides' lengths are compared, each seam end may move to any real vertex (real_vertices
  /// with `vertex_turn_deg`) within a quarter of the seam's length, clamped to [min_end_shift_cm, max_end_shift_cm]; the
  /// best-agreeing choice counts (an end with no vertex in reach stays).
  double vertex_turn_deg = 3.0;
  double min_end_shift_cm = 1.5;
  double max_end_shift_cm = 5.0;
  /// Twins whose stored loops run opposite ways (one drawn as seen from the other face: GarmentCode
  /// draws back pieces mirrored, so a sleeve's front half runs counter-clockwise and its back half,
  /// otherwise the same outline to a few millimetres, clockwise) are decided by the loop direction
  /// instead of by length: the claim goes to the twin whose loop runs the way the claimed panel's
  /// does. In the gcd corpus 99 % of the length of torso–sleeve seams joins panels of one loop
  /// direction (other seams: half and half). Used only for patterns read from GarmentCode JSON
  /// (Pattern::garmentcode_loops): DXF and SVG loops run as the file draws them. gcd val,
  /// anonymised: point F1 0.7647 → 0.7956, up to interchangeable panels 0.8465 → 0.8769; torso–
  /// sleeve pairs given to the other half 159 → 11 of 410 (docs/RESULTS.md "Session 11").
  bool by_loop_direction = true;
  /// With by_loop_direction, twins whose loops run opposite ways may differ this much in perimeter
  /// and in area (a sleeve's back half can be several per cent smaller in area than its front half). gcd val,
  /// anonymised, up to interchangeable panels: 0.03 / 0.06 / 0.10 / 0.15 / 0.25 / 0.5 / 1.0 gave
  /// point F1 0.9225 / 0.9251 / 0.9256 / 0.9260 / 0.9268 / 0.9264 / 0.9256 (docs/RESULTS.md "Session 13").
  double loop_tolerance = 0.25;
  /// The loser of a competition keeps what it claims beyond the winner's stretch (the winner's
  /// samples cleared from its reading) when the winner's claim and that rest are each at least
  /// `remainder_min_cm` long and the rest is within `remainder_max_ratio` × of the loser's lit
  /// length on its own panel; otherwise it is dropped. A skirt's front and back (twins) both
  /// claiming the waistband: the front takes its half, the back keeps the other.
  bool keep_remainder = true;
  double remainder_min_cm = 5.0;
  double remainder_max_ratio = 1.5;
  /// With keep_remainder, where the winner claims one stretch whose length is within
  /// `split_tolerance` of the two twins' own lit lengths together, and the winner's own is at most
  /// `split_max_share` of it, the stretch is cut in two at the winner's length and the loser gets
  /// the other part (a one-piece waistband sewn to a skirt's front and back).
  bool split_shared = true;
  double split_tolerance = 0.15;
  double split_max_share = 0.8;
  /// With stage 1's labels: two claims on one stretch by collar pieces (label collar: collars,
  /// hoods, lapels) that are no twins are decided by length as twins are, the winner's relative
  /// mismatch at most `collar_exact`, the loser's larger by at least `collar_margin` — GarmentCode
  /// never gathers a collar or a hood onto the neckline (none of 1,483 such seams measured,
  /// docs/RESULTS.md "Session 27").
  bool collar_lengths = true;
  double collar_exact = 0.03;
  double collar_margin = 0.1;
  /// Where the claimed panel is a waistband (stage 1's label), a winner whose rival's claim is
  /// dropped passes the seam confidence floor with the rival's pair probability where that is
  /// higher (PairEvidence::rival_probability): stage 1 shares its belief that a waistband half is
  /// sewn to one of two near-identical skirt pieces between them, and the competition decided
  /// which (rand_RWFZMUL7G5: each pair under the floor). For any claimed panel, tiered and
  /// levelled skirts lost more than plain ones gained (docs/RESULTS.md "Session 35"). Where the
  /// winner (s, w) beat (s, l) on waistband s and (w, s2) on w, the pair left over, (l, s2), is
  /// the other half of that decision and passes the floor with the two losers' probabilities too.
  bool winner_takes_probability = true;
};

/// How the predictor prepares a pattern for the networks. GarmentCode panels (the training data)
/// stand upright (Y up, along the body) and every piece cut on the fold is drawn as two halves.
/// CAD systems lay pieces out for cutting: the Gerber exports in ../shared/data/dxf all have the
/// grain line along x with the piece's top toward +x, and give cut-on-fold pieces whole.
enum class Orientation {
  kAsRead,  ///< the networks see the geometry as read
  /// When panels carry grain lines (DXF layer 7, so only CAD input): the whole pattern is turned
  /// by grain_turn so that the grain stands vertical, the top toward +x going up; then, with
  /// PredictorOptions::split_halves, symmetric pieces are cut into halves (halves.h). No grain
  /// lines (GarmentCode, SVG): as read.
  kGrain,
};

/// The counter-clockwise turn (degrees, in (−90, 90]) that makes the pattern's dominant grain
/// direction vertical, +x going to +y when the grain runs along x: the axial mean of the panels'
/// grain lines weighted by their lengths (lines shorter than 1 mm ignored). NaN when no panel has
/// a grain line.
double grain_turn(const Pattern& pattern);

/// PredictorOptions::front_by_neckline: per piece of `upright` (the turned pattern that
/// split_halves cut into `halved`), kFrontBodice or kBackBodice for pieces halved upright whose two
/// halves stage 1 reads as bodices (`half_labels`: top label per panel of halved.pattern), when
/// there are two or more and their neckline depths (top of the piece minus the upper axis crossing)
/// span ≥ `min_difference_cm`: deeper than the middle of that span → front. kUnknownLabel elsewhere.
std::vector<int> bodices_by_neckline(const Pattern& upright, const HalvedPattern& halved,
                                     const std::vector<int>& half_labels, double min_difference_cm = 1.0);

/// PredictorOptions::rejoin (joining_pairs).
struct RejoinOptions {
  /// Unsewn stretches (ended by seams and by corners turning more than corner_turn_deg) shorter
  /// than this (cm) are not paired.
  double min_free_cm = 3.0;
  double corner_turn_deg = 45.0;
  /// Only groups of at most this share of the cloth's area are paired (cuffs, collars; not a
  /// skirt's tier).
  double max_group_share = 0.05;
  /// A pair's two unsewn stretches are at most this many times as long as each other.
  double max_length_ratio = 1.6;
  /// Kinds of partner (a panel with its copies and mirror twins) per panel outside the largest
  /// group, the closest in unsewn length first.
  int max_kinds = 8;
  /// No second reading when there are more pairs than this.
  int max_pairs = 100;
  /// The pair probability the pairs get (at least) as candidates.
  double pair_probability = 0.5;
};

struct PredictorOptions {
  /// See Orientation; the turn applied is reported in Prediction::turn_deg.
  Orientation orientation = Orientation::kGrain;
  /// With Orientation::kGrain on CAD input: cut symmetric pieces into halves for the networks and
  /// map the seams back (split_halves / seams_on_wholes). A piece whose halves stage 1 reads as
  /// skirt panels is left whole (GarmentCode draws skirt panels whole).
  bool split_halves = true;
  /// With split_halves: when halved pieces come out with no seam at all, the pattern is read
  /// again with those pieces whole, and that reading is kept when it leaves fewer pieces unsewn
  /// (a racer-back tank top's halves look like nothing GarmentCode has; docs/RESULTS.md "Session 15").
  bool unsewn_halves_whole = true;
  /// With split_halves: also halve symmetric pieces of input without grain lines (GarmentCode
  /// JSON), as it stands. GarmentCode draws torsos as halves already; other conventions (the 2021
  /// templates, whole fronts and backs) do not.
  bool halves_without_grain = false;
  /// Input without grain lines whose loops do not follow GarmentCode's convention
  /// (loops_follow_garmentcode: the 2021 templates, a file with every loop one way): each torso or
  /// trouser piece that stage 1 reads as a front (p ≥ 0.5) but runs clockwise, or as a back but runs
  /// counter-clockwise, is mirrored before the networks (pieces_to_mirror), so that the networks
  /// see backs drawn mirrored as in all their training data. Mirroring keeps the vertex order and
  /// every arc-length position, so the seams found apply to the input as they are; the loop
  /// rules stay off for such input (the front/back labels follow the redrawn loops). On CAD input
  /// (split_halves) the halves of the pieces the neckline rule calls backs are shown mirrored.
  bool convention_by_labels = true;
  HalvesOptions halves;
  /// With split_halves: when two or more halved pieces read as bodices and their necklines (the
  /// depth of the upper axis crossing below the piece's top) differ by ≥ 1 cm, the deeper ones are
  /// the fronts and the others the backs (the pattern-making rule; stage 1 swaps them on CAD
  /// pieces, whose cut lines include seam allowance). Stage 2 is given these labels; their
  /// confidence is stage 1's probability of a bodice, front or back.
  bool front_by_neckline = true;
  /// Test-time mirroring: both networks also see the pattern reflected (x ↦ −x, left and right
  /// labels swapped) and the two readings are averaged (label and connection probabilities; seam
  /// maps at each boundary sample).
  /// Off: on gcd val point F1 +0.002 but seam F1 −0.006 at twice the cost; averaging stage 1 alone
  /// was worse (docs/RESULTS.md "Session 8: mirror averaging").
  bool mirror_average = false;
  std::string topology_model = "models/topology.pt";
  std::string seam_model = "models/seam.pt";
  /// Connectivity threshold of the candidate graph. Lower than the topology model's own best-E-F1
  /// threshold (stored in the model; used when this is < 0): stage 2 and reconstruction prune false
  /// candidates, so recall is worth more here (0.3 chosen on gcd val, docs/RESULTS.md; 0.25 since
  /// session 15, once label_pair_plausibility removes the implausible pairs: "Session 15").
  double connectivity_threshold = 0.25;
  /// > 0: a pair above the threshold stays a candidate only when it is among the `max_partners`
  /// most probable partners of at least one of its two panels. Bounds stage 2's cost (it grows
  /// with the number of candidate pairs) on garments with many similar panels. 0: no cap.
  int max_partners = 0;
  /// Candidate self pairs (darts) for every panel.
  bool self_pairs = true;
  /// A self pair's map becomes evidence only when the mean probability of its samples at or above
  /// ½ reaches this. Every panel is a self-pair candidate but few have darts; the seam net lights up
  /// dart-less panels with middling confidence (measured in docs/RESULTS.md: 0.98 lifts gcd-val
  /// point F1 from 0.642 to 0.693 at unchanged self-stitch recall). 0 keeps every self map.
  double self_pair_min_confidence = 0.98;
  /// Each boundary sample is sewn to at most one partner: at every sample of a panel only the map
  /// (over all of the panel's candidate pairs, self pair included) with the highest probability
  /// keeps its value; the others are set to 0 there. Removes the overlapping claims the seam net
  /// makes (docs/RESULTS.md has the measurement).
  bool exclusive_samples = true;
  /// α of keep_strongest_per_sample: maps compete by value · p_pair^α (0: by value alone).
  double exclusive_pair_exponent = 0;
  /// > 0: exclusive samples keep both sides of a pair consistent (keep_consistent_per_sample), in
  /// at most this many rounds; 0: each panel decided on its own (keep_strongest_per_sample).
  /// gcd val point F1 0.7912 → 0.7955, connectivity F1 0.726 → 0.747 (docs/RESULTS.md "Session 9").
  int consistent_rounds = 5;
  double consistent_keep_fraction = 0.5;  ///< 0.3 and 0.7 were worse
  /// Identical panels sewn to each other (the gores of a flared skirt) become a ring
  /// (ring_interchangeable) before twins and exclusive samples. Up to interchangeable panels gcd
  /// val point F1 0.7997 → 0.8179; the strict score falls (0.7955 → 0.7748): the ground truth
  /// names one of the equally right rings (docs/RESULTS.md "Session 9").
  bool ring_interchangeable = true;
  int ring_min_members = 5;  ///< 4 rings cuffs that are two tubes of two
  /// The panels sewn along a ring's tops or hems (waistband, torsos, flounce) share the members
  /// out (share_ring_partners) instead of each member claiming the partner's whole edge. gcd val,
  /// anonymised: up to interchangeable panels point F1 0.8443 → 0.8465, connectivity F1 0.851 →
  /// 0.865, success 0.362 → 0.377; strict point F1 0.7666 → 0.7647, as for rings
  /// (docs/RESULTS.md "Session 11").
  bool ring_partners = true;
  /// share_ring_partners' max_length_ratio. 1.6 until session 26; with ring_partner_darts, 2.0
  /// (a bodice's bottom gathered 1.8× onto many gores' tops, rand_6N8ZV0QG6S): gcd val,
  /// anonymised, up to interchangeable panels 0.9495 → 0.9497 (one garment higher, none lower),
  /// gc-mean unchanged (docs/RESULTS.md "Session 26").
  double ring_partner_max_ratio = 2.0;
  /// share_ring_partners' step_over_darts: a partner's runs separated by stretches its own
  /// self-pair map lights (the darts in a bodice's bottom edge) are one waist. gcd val,
  /// anonymised, up to interchangeable panels point F1 0.9491 → 0.9495, connectivity F1 0.944 →
  /// 0.951; gc-mean 0.9532 → 0.9534, 0.953 → 0.957 (docs/RESULTS.md "Session 26").
  bool ring_partner_darts = true;
  /// > 0: a pair is a candidate only when the chance that its two panels' labels (stage 1's
  /// probabilities) form a pair of labels sewn together in the training data
  /// (label_pair_plausibility) is at least this: no left sleeve sewn to a right sleeve, no collar
  /// to a sleeve. 0: off. gcd val, anonymised: point F1 0.8331 → 0.8329, up to interchangeable
  /// panels 0.9270 → 0.9273; gc-mean 0.8031 → 0.8046, 0.9317 → 0.9322 (0.3 was lower on both).
  /// docs/RESULTS.md ("Session 15").
  double min_label_pair_plausibility = 0.1;
  /// GarmentCode JSON only (Pattern::garmentcode_loops): the short tail seams where an armhole
  /// and a sleeve cap are sewn proportionally and the shoulder misses the cap top
  /// (split_ring_tails, reconstruct/ring_tails.h). Measured in docs/RESULTS.md ("Session 12").
  bool ring_tails = true;
  RingTailOptions ring_tail;
  /// Band ends closed at junctions (close_junctions, reconstruct/ring_tails.h): collar, cuff and
  /// waistband halves sewn to each other where the pieces they are sewn to meet. Measured in
  /// docs/RESULTS.md ("Session 12"). Its displace_copies (an end sewn to a same-way copy of its
  /// own panel that is sewn to it twice moves to the band's other half; only where loops tell
  /// mirroring, `--no-displace-copies` to leave it): gcd val, anonymised, up to interchangeable
  /// panels point F1 0.9486 → 0.9491 (7 garments higher, none lower), gc-mean val 0.9525 → 0.9532
  /// (docs/RESULTS.md "Session 26").
  bool close_junctions = true;
  JunctionClosureOptions junction_closure;
  /// Mirror completion (complete_by_symmetry, reconstruct/symmetry.h): a seam gets its mirror
  /// image where that is still free — between symmetric midline pieces (or a dart on one) and,
  /// with symmetry.twins, between a left piece's and its right's mirror twins. Panels stage 1
  /// reads as sleeves are never their own image. Measured in docs/RESULTS.md ("Session 15").
  bool mirror_seams = true;
  SymmetryOptions symmetry;
  /// Seam directions from the junctions at their ends (orient_by_junctions,
  /// reconstruct/directions.h): a seam whose ends agree better with its neighbours start to start
  /// (a collar stand on its neckline) is turned; the last step. Measured in docs/RESULTS.md
  /// ("Session 16").
  bool junction_directions = true;
  /// Before that, a pair's two seams joined side to wrong side are exchanged where the junctions say
  /// so (uncross_by_junctions, reconstruct/directions.h). Measured in docs/RESULTS.md ("Session 17").
  bool uncross_seams = true;
  /// Seams that disagree with their junctions either way and are at most this long are dropped
  /// before band ends are closed (drop_disagreeing_seams; 0: none). Measured in docs/RESULTS.md
  /// ("Session 16").
  double drop_disagreeing_cm = 10;
  DirectionOptions directions;
  /// The networks know GarmentCode's adult sizes: when a reading leaves panels without any seam,
  /// the pattern is read again at each of these scales, and the reading that leaves the fewest
  /// panels unsewn is kept (the original on a tie). A child-sized T-shirt (the 2021 tee, 43 cm
  /// wide) reads as trousers and a skirt at its own size. Empty: never. docs/RESULTS.md
  /// ("Session 15").
  std::vector<double> rescale_factors{1.3, 0.8};
  /// A garment is one piece of cloth: when the seams leave the panels in more than one group
  /// (cuffs read as collars, their pairs with the sleeves under the candidate threshold), the
  /// pattern is read again with the pairs that could join the groups (joining_pairs) made
  /// candidates, and that reading is kept when it joins groups (Prediction::rejoined).
  bool rejoin_groups = true;
  RejoinOptions rejoin;
  /// Before exclusive samples, a stretch that two twin partners claim goes to the pair whose sides
  /// have equal lengths (resolve_twin_claims). Measured in docs/RESULTS.md ("Session 7: twin claims
  /// decided by length").
  bool resolve_twins = true;
  TwinOptions twins;
  /// resolve_twin_claims with the interchangeable copies: on GarmentCode JSON a copy's claim loses
  /// to an oppositely drawn twin's (tubes join a front and a back half). Measured in
  /// docs/RESULTS.md ("Session 13").
  bool tubes_by_loop_direction = true;
  /// Interchangeable copies (four equal cuffs) share stage 1's belief: a sleeve half connects to
  /// one of four copies, so each gets ~1/4 and the pair misses the candidate threshold. true: a
  /// pair (a, b) with b one of a group of 2 to ring_min_members − 1 copies (all sizes without
  /// rings) that a is not in is a candidate, and weighs its seams, by the chance that a connects to
  /// any copy, 1 − Π(1 − c_ag); the copies' claims are then shared out and their in-group pairs
  /// kept where their partners are linked (assign_interchangeable, links at stage-1 probability ≥
  /// group_link_probability). gcd val, anonymised (eval stitches --anonymise 1): seam F1 up to
  /// interchangeable panels 0.802 → 0.825, connectivity F1 0.778 → 0.821, strict garment success
  /// 0.323 → 0.327; the strict point F1 falls 0.7754 → 0.7670, since a copy's seam lands on the
  /// file's copy only by chance (docs/RESULTS.md "Session 10").
  bool group_candidates = true;
  double group_link_probability = 0.7;  ///< 0.3 / 0.5 / 0.9 within 0.001
  /// Copies are given to partners whose loops run the same way first (assign_interchangeable's
  /// `clockwise`); GarmentCode JSON input only (Pattern::garmentcode_loops), as
  /// TwinOptions::by_loop_direction. gcd val, anonymised, on top of it: point F1 0.7956 → 0.8159,
  /// up to interchangeable panels 0.8769 → 0.9040.
  bool copies_by_loop_direction = true;
  /// Seams between pieces of two different pairs of mirror twins (or of two copies) that join the
  /// garment's left to its right get one end moved onto its panel's twin (keep_sides_apart,
  /// reconstruct/sides.h): the twins' sides are chosen to agree with the most seam length. gcd val,
  /// anonymised: point F1 0.8422 → 0.8448, up to interchangeable panels 0.9425 → 0.9458, success ~
  /// 0.685 → 0.704; gc-mean 0.8178 → 0.8211, ~ 0.9454 → 0.9506 (docs/RESULTS.md "Session 22").
  bool sides_apart = true;
  /// A pair of copies kept as a tube takes the probability that the copy is sewn to any of its
  /// copies, 1 − Π(1 − p), instead of stage 1's share of it (four equal cuffs: 0.54 per pair, the
  /// seam under the confidence cut); see assign_interchangeable's `raise_tubes` for when. gcd val,
  /// anonymised: point F1 up to interchangeable panels 0.9352 → 0.9384 (gc-mean 0.9432 → 0.9439),
  /// no garment lower; strict 0.8392 → 0.8395 (gc-mean 0.8175 → 0.8162: tubes of copies the file
  /// names the other way round).
  bool raise_tube_pairs = true;
  /// Tubes of copies sewn to tubes of copies decided through the tubes they are sewn to
  /// (assign_interchangeable's `chained_tubes`): four equal cuff skirts on four equal cuffs.
  bool chained_tubes = true;
  /// Copies that claim two or more separate stretches of one partner, each about as long as a
  /// copy's own sewn length (two equal godet inserts, the two V cuts of one skirt panel's hem), are
  /// shared out one per stretch instead of one per partner; copies spread so are not given to a
  /// later partner once taken (assign_interchangeable's `copy_slots_apart`).
  bool copy_slots_apart = true;
  /// With copy_slots_apart: a partner's run lit across several copies' lengths (V cuts side by
  /// side filling a hem, as GarmentCode's GodetSkirt cuts them) is split into its V cuts — three
  /// corners whose two stretches are equal and together one copy long — one slot each
  /// (assign_interchangeable's `corners`; docs/RESULTS.md "Session 31").
  bool cut_slots = true;
  /// Seam sides that stop a few cm short of a corner, or run a few cm past one, where the other side
  /// ends at a corner are moved onto it when that brings the two lengths together
  /// (extend_to_corners, reconstruct/corners.h). gcd val, anonymised: point F1 0.8395 → 0.8418, up
  /// to interchangeable panels 0.9425 → 0.9448, success ~ 0.688 → 0.704; gc-mean 0.8209 → 0.8233,
  /// ~ 0.9476 → 0.9505 (docs/RESULTS.md "Session 25").
  bool extend_to_corners = true;
  /// Collar pieces sewn each to the other's neckline exchanged where lengths then agree
  /// (exchange_collar_partners; GarmentCode never gathers a collar). docs/RESULTS.md "Session 27".
  bool collar_exchange = true;
  double collar_exchange_mismatch = 0.2;
  double collar_exchange_agreement = 0.1;
  /// Collar seams left gathered carried on onto the vertex their shorter side stopped short of,
  /// taking the stretch from the neighbouring seam, or pulled back onto the vertex their longer
  /// side ran past (ungather_collar_seams, reconstruct/corners.h; docs/RESULTS.md "Session 28").
  bool collar_ungather = true;
  CollarUngatherOptions collar_ungather_options;
  /// Two alike collar or bodice pieces that a sure pair's map lights on a free edge each, but that
  /// are not sewn to each other, sewn there (sew_alike_centres, reconstruct/corners.h): a
  /// collar's two back halves at the centre back.
  bool alike_centres = true;
  AlikeCentreOptions alike_centre_options;
  /// A panel left with no seam let into a seam between two others whose sides it matches in
  /// length, one on each side of its box (insert_unsewn_panels, reconstruct/insert.h): the side
  /// panels of a four-panel skirt that both networks read as a two-panel one.
  bool insert_unsewn = true;
  InsertOptions insert_options;
  /// Tiers stacked by their lengths: the tubes of skirt or waistband pieces (stage 1's labels),
  /// each tier's top sewn to the hem just shorter than it (stack_tiers, reconstruct/tiers.h).
  bool stack_tiers = true;
  TierStackOptions tier_stack;
  CornerExtensionOptions corner_extension;
  /// A stretch sewn to two halves of one piece (one label, sewn to each other) shared out in
  /// proportion to their lengths (share_junctions_by_length, reconstruct/corners.h): an
  /// asymmetric bodice on its skirt or waistband. Off: GarmentCodeData (gcd) shares such a
  /// stretch about so, GarmentCode's mean-body set (gc-mean) at its middle, as the maps read it;
  /// gcd val ~ point F1 0.9603 → 0.9621, gc-mean 0.9626 → 0.9606 (docs/RESULTS.md "Session 34").
  bool share_junctions = false;
  JunctionShareOptions junction_share;
  /// Seam sides that run round a sharp corner by a few cm, or stop short of one, moved onto it
  /// where the end they meet is at a corner, gathered or not (snap_to_sharp_corners,
  /// reconstruct/corners.h); before extend_to_corners. gcd val, anonymised, after align_vertices:
  /// ~ point F1 0.9586 → 0.9603, success 0.754 → 0.765; gc-mean 0.9622 → 0.9626, 0.784 → 0.789
  /// (docs/RESULTS.md "Session 34").
  bool sharp_corners = true;
  double sharp_turn_deg = 45.0;
  SharpCornerOptions sharp_corner_options;
  /// Seam sides that both run on past sharp corners (sharp_turn_deg) trimmed back to them where
  /// the lengths then agree (trim_to_agreeing_corners, reconstruct/corners.h); before
  /// sharp_corners.
  bool trim_corners = true;
  CornerTrimOptions corner_trim;
  /// Seams sewn vertex to vertex where both sides cross outline vertices that the linear
  /// correspondence puts near each other (align_at_vertices, reconstruct/corners.h), the last step.
  /// gcd val, anonymised: ~ point F1 0.9577 → 0.9586, success 0.746 → 0.754; gc-mean unchanged.
  bool align_vertices = true;
  VertexAlignOptions vertex_align;
  /// GarmentCode JSON: a candidate pair (a, b) makes (a, t) a candidate for every oppositely drawn
  /// twin t of a skirt or waistband b (add_twin_candidates), read by stage 2 in a second pass, a
  /// small graph of the made pairs and their sources, with the twins' labels exchanged
  /// (twin_exchanges; the candidates' own maps come from the graph without them); each such pair
  /// may only take its source's place, where it wins their twin claim (take_twin_places) — a
  /// waistband's or a skirt's front and back that stage 1 read the wrong way round. gcd val,
  /// anonymised: point F1 0.8392 → 0.8422, up to interchangeable panels 0.9395 → 0.9425, success ~
  /// 0.673 → 0.685, six garments higher, none lower; gc-mean 0.8169 → 0.8178, ~ 0.9446 → 0.9454
  /// (one higher, none lower); docs/RESULTS.md "Session 21".
  bool twin_candidates = true;
  /// > 0: a candidate pair of a collar and a front or back bodice (stage 1's labels) with an edge
  /// of the same length (believe_collars_by_edge_length) is believed at least this much in
  /// reconstruction: GarmentCode sews a collar stand on its neckline length for length, and stage
  /// 1, one label for every collar piece, reads collar fronts and backs the wrong way round (p 0.25
  /// for the true pairs, 0.52 for the swapped ones, rand_OCYJ9TEWHX). gcd val, anonymised: point F1
  /// up to interchangeable panels 0.9384 → 0.9392, gc-mean 0.9439 → 0.9448, no garment lower;
  /// strict 0.8395 → 0.8393 / 0.8162 → 0.8169. Raising such pairs to candidates before stage 2
  /// instead gave 0.9386 (0.8383).
  double collar_edge_probability = 0.7;
  /// The networks and every step after them see each loop started at its canonical start (the
  /// highest corner; raster::with_canonical_starts) and the seams are moved back onto the loops as
  /// given: steps that line up the samples of identical panels by index (rings of equal gores)
  /// then read corresponding points whichever vertex a file starts each copy at.
  bool canonical_starts = true;
  /// Stage 1's front and back probabilities of a bodice or trouser piece are merged into the label
  /// its loop direction names (GarmentCode: fronts counter-clockwise, backs clockwise; in the gcd
  /// corpus without exception for torsos and trouser pieces); GarmentCode JSON input only. gcd val,
  /// anonymised, on top of the other loop steps: point F1 0.8159 → 0.8184 (gc-mean 0.7926 → 0.7979).
  bool labels_by_loop_direction = true;
  /// > 0: resample the boundaries into straight pieces of this length before rasterising (robustness
  /// to CAD exports that come as dense polylines).
  double resample_cm = 0;
  /// Learned cluster matcher (matcher.h, `seamnet train matcher`); empty: geometric matching.
  std::string matcher_model;
  /// The models of a folder: DIR/topology.pt, DIR/seam.pt and DIR/matcher.json when it exists
  /// (else geometric matching), what `seamnet predict` and `eval stitches` read with --models DIR.
  void use_models(const std::string& dir);
  /// Reconstruction for learned maps: a sample is sewn at map value ≥ 0.2 (after exclusive
  /// samples only the winning map has a value there), runs < 2 cm dropped (unless they snap to a
  /// whole short edge), matched clusters whose lengths differ more than 3× dropped, seams below
  /// confidence 0.4 dropped unless their maps alone are ≥ 0.9 sure, clusters balanced (step 3b)
  /// (each measured on gcd val, docs/RESULTS.md "How each step of the predictor was chosen",
  /// "Session 28", "Session 35").
  ReconstructOptions reconstruct = [] {
    ReconstructOptions r;
    r.threshold = 0.2;
    r.min_segment_cm = 2.0;
    r.drop_over_gathering = true;
    r.min_seam_confidence = 0.4;
    r.sure_map_confidence = 0.9;
    r.balance_clusters = true;
    return r;
  }();
};

struct Prediction {
  std::vector<int> labels;                        ///< #N labels (decode_labels: argmax; interchangeable panels together)
  std::vector<double> label_confidence;           ///< #N their probabilities
  std::vector<std::vector<double>> connectivity;  ///< #N × #N
  std::vector<std::pair<int, int>> candidate_pairs;  ///< unordered, a ≤ b
  std::vector<Seam> seams;
  std::vector<std::string> warnings;
  double connectivity_threshold = 0.5;
  /// Counter-clockwise turn (degrees) applied to the pattern before the networks (Orientation).
  double turn_deg = 0;
  /// Pieces the networks saw as two halves (PredictorOptions::split_halves), of which sleeves.
  int halved_pieces = 0, halved_sleeves = 0;
  /// Pieces the networks saw mirrored to GarmentCode's drawing convention
  /// (PredictorOptions::convention_by_labels), by index.
  std::vector<int> mirrored_panels;
  /// The scale the kept reading saw the pattern at (PredictorOptions::rescale_factors; 1: as given).
  double scale = 1.0;
  /// The kept reading is the one at PredictorOptions::rejoin_threshold (the first left the panels in
  /// separate groups).
  bool rejoined = false;
  /// Wall time of the steps (s): inputs + stage 1, stage 2 (seam maps), reconstruction + writer check.
  double seconds_stage1 = 0, seconds_stage2 = 0, seconds_reconstruct = 0;
};

/// The pairs that could join a reading's groups of panels: each panel of a group other than the
/// largest (by area) and of at most max_group_share of the cloth is paired with the panels of other groups that have a stretch no seam covers within
/// max_length_ratio of one of its own; of those, the max_kinds kinds (a panel, its copies and
/// mirror twins) closest in length, not its own kind.
std::vector<std::pair<int, int>> joining_pairs(const Pattern& pattern, const std::vector<Seam>& seams,
                                               const RejoinOptions& options);

/// Σ over label pairs (x, y) sewn together somewhere in the training split of pa[x]·pb[y]: how
/// likely two panels with these label probabilities are a pair of kinds that is ever sewn.
double label_pair_plausibility(const std::vector<float>& pa, const std::vector<float>& pb);

/// Per panel and boundary sample, keeps the probability of the strongest of the panel's readings
/// (PairEvidence::a of pairs with panel_a == p, ::b of pairs with panel_b == p) and zeroes the
/// others; ties go to the earlier pair. All readings of one panel must have the same length.
/// With pair_exponent α > 0 the readings compete by value · p_pair^α (PairEvidence::pair_probability,
/// the stage-1 connection probability; 1 for self pairs): a doubtful candidate pair loses the
/// samples to a likely one. The kept values themselves are unchanged.
void keep_strongest_per_sample(std::vector<PairEvidence>& evidence, int panel_count, double pair_exponent = 0);

/// keep_strongest_per_sample with both sides of a pair kept consistent. Deciding each panel on its
/// own can cross two pairs: with a sleeve's two near-identical halves F and B and the two torsos,
/// the front torso's armhole goes to (front, F) while F's cap goes to (back, F), and (front, F) is
/// left with one side only. In rounds: the open pairs compete per sample (the strongest reading
/// keeps its value); a pair that kept ≥ keep_fraction of its claim (samples ≥ threshold of its
/// original readings) on every side is committed, and the samples it holds are locked; the others
/// start the next round from their original readings on the unlocked samples, and one that has lost
/// more than 1 − keep_fraction of a side's claim to locked samples drops out. Stops when a round
/// commits nothing or after max_rounds. Returns the number of rounds that committed pairs. The
/// first round is exactly keep_strongest_per_sample (α = 0).
int keep_consistent_per_sample(std::vector<PairEvidence>& evidence, int panel_count, double threshold,
                               double keep_fraction = 0.5, int max_rounds = 5);

/// A run of boundary samples, cyclic: [first, first + count) modulo the sample count.
struct SampleRun {
  size_t first = 0, count = 0;
};

/// Stage 1's label probabilities (#N × 12) with each bodice's and trouser piece's front and back
/// probabilities merged into the one its loop direction names: GarmentCode draws front pieces
/// counter-clockwise and back pieces mirrored, clockwise (every torso and trouser piece of the gcd
/// corpus). Skirt panels are left alone (front skirt panels run either way there, gores all one
/// way). Only meaningful for Pattern::garmentcode_loops.
torch::Tensor front_back_by_loop_direction(const torch::Tensor& probs, const Pattern& pattern);

/// Whether the pattern's loop directions carry GarmentCode's convention (fronts counter-clockwise,
/// backs drawn mirrored, clockwise): a GarmentCode JSON file (Pattern::garmentcode_loops) whose
/// panels run both ways. A file with every loop one way was drawn by another convention (every
/// piece as seen from outside, as the 2021 templates and CAD do), and its loops decide nothing:
/// the loop-direction rules would call every torso piece a front.
bool loops_follow_garmentcode(const Pattern& pattern);

/// PredictorOptions::convention_by_labels: the panels whose stage-1 label (`label_probs`, #N × 12;
/// top label with p ≥ min_probability) is a front bodice or front trouser piece drawn clockwise,
/// or a back one drawn counter-clockwise. Trouser pieces are told front from back by area when
/// their areas differ by ≥ 8 %: the larger ones are the backs.

/// The second step of PredictorOptions::convention_by_labels, after a first prediction on the
/// pattern with its torso and trouser pieces already drawn as GarmentCode draws them: every piece
/// labelled sleeve, collar or waistband takes the loop direction of the torso or trouser piece it
/// shares the longest predicted seam with (≥ min_seam_cm; GarmentCode sews these to torsos and
/// trousers drawn the same way, 99–100 % of the length in the gcd corpus). Returns the pieces that
/// run the other way (to be mirrored).
/// With `mirrored` (per panel, or empty): for input whose loops tell nothing (loops_tell_mirroring
/// false), a follower is to be mirrored when the torso or trouser piece it is sewn to was mirrored,
/// instead of comparing loop directions.
std::vector<int> pieces_to_mirror_by_seams(const Pattern& pattern, const std::vector<int>& labels,
                                           const std::vector<Seam>& seams, double min_seam_cm = 5.0,
                                           const std::vector<bool>& mirrored = {});
/// `by_loops` false (loops_tell_mirroring: SVG, or JSON converted from SVG or DXF, whose loops run
/// whichever way the file drew them, every piece seen from outside): every back is mirrored and no
/// front, whatever its loop.
std::vector<int> pieces_to_mirror(const Pattern& pattern, const torch::Tensor& label_probs, double min_probability = 0.5,
                                  bool by_loops = true);

/// Whether a loop's direction tells a mirrored piece from one seen from outside: GarmentCode JSON
/// (either dialect), not SVG or JSON converted from SVG or DXF (properties.source_format).
bool loops_tell_mirroring(const Pattern& pattern);

/// The runs of samples with prob ≥ threshold at least min_run_cm long (samples spacing_cm apart),
/// in boundary order from the first sample off; none when every sample is on.
std::vector<SampleRun> runs_above(const std::vector<float>& prob, double threshold, double spacing_cm,
                                  double min_run_cm);

/// A ring made by ring_interchangeable: its members in ring order (member i's second side is sewn
/// to member i + 1's first) and each member's two sides.
struct InterchangeableRing {
  std::vector<int> members;
  std::vector<std::array<SampleRun, 2>> sides;
};

/// Identical panels sewn among themselves. The seam net cannot break the symmetry of interchangeable
/// panels (raster::interchangeable_panels: identical inputs): for the twelve equal gores of a skirt
/// every gore–gore map is the same blur over both side edges, at a low value, and stage 1 spreads
/// its belief over all the partners. Per group of at least `min_members` whose in-group maps show,
/// on every member, exactly two sewn runs (samples whose strongest in-group reading is ≥ threshold,
/// runs ≥ min_run_cm), the runs are ordered along the axis that separates them on the first member,
/// and the in-group evidence is replaced by a ring in panel order: member i's second side with
/// member i + 1's first, the last member's with the first's. Which identical panel goes where is not
/// in the pattern; any order is as right. Smaller groups are left alone: two identical panels are
/// one pair already (reconstruction matches its two runs), and four identical cuffs are two tubes
/// of two, not a ring (measured in docs/RESULTS.md, "Session 9"). A ring side's values are 1 − Π(1 − m) over the member's in-group
/// readings; the ring pairs' probability is 1 − (Π over in-group pairs of (1 − c))^(2/k) (the
/// chance of the ring's share of links), at least c itself. Returns the number of rings made.
int ring_interchangeable(std::vector<PairEvidence>& evidence, const std::vector<int>& group,
                         const std::vector<Boundary>& boundaries, const std::vector<std::vector<double>>& connectivity,
                         double threshold, double min_run_cm, int min_members = 5,
                         std::vector<InterchangeableRing>* rings = nullptr);

/// The panels sewn along a ring's other edges: the waistband (or the two torso halves, front and
/// back) on the gores' tops, a flounce on their hems. Every member's map for such a partner P is
/// the same (the members are identical), so P's whole waist is claimed by each member, and
/// exclusive samples give it to one of them. `corners`: per panel, the stored-loop positions of its
/// corners (real_vertices); the runs below grow to the corners just outside their ends (by at
/// most their own length), as the seam net lights a waistband's edge only partly. Per ring: the outside panels with evidence on at
/// least two members are grouped into rows by the member run they light (the longest run of the
/// members' strongest reading for that partner; one row per run: tops, hems); a row is shared out
/// when its partners' runs (the longest run of each partner's strongest reading over the members)
/// have a total length within a factor max_length_ratio of the members' total (GarmentCode's waists
/// match; a larger mismatch means a partner the maps light only partly or not at all, and sharing
/// then misplaces every member: gcd val, ratio 3 against 1.6, docs/RESULTS.md "Session 11"). The members, in ring order or
/// its reverse (whichever keeps the sewn sides running opposite along the stored loops: the ring's
/// member i meets member i + 1 at the corner its run ends in, so along the partners' loops the
/// members come in the order their runs' ends point to), and the partners, in the cyclic order
/// whose run ends are best linked by the partners' own pairs (tried exhaustively, at most 6
/// partners), are laid end to end, scaled to the same length, and each (partner, member) pair keeps
/// the stretch of both runs that falls on the other: pairs that share nothing are removed, missing
/// ones added. Values are the strongest readings over the members (partner side) and over the
/// row's partners (member side); the pairs' probability is the chance that the partner connects to
/// any member, 1 − Π(1 − c). Which member takes which stretch is, as the ring, one of the equally
/// right choices. `step_over_darts`: a partner's other runs join its longest one, in loop order,
/// where the stretch between them is a dart — most of it lit by the partner's own self-pair map
/// (evidence with panel_a = panel_b), at most 40 % of its outline; the dart's samples go to no
/// member and the waist's length counts its sewn samples only. Returns the number of rows shared out.
int share_ring_partners(std::vector<PairEvidence>& evidence, const std::vector<InterchangeableRing>& rings,
                        const std::vector<Boundary>& boundaries, const std::vector<std::vector<double>>& connectivity,
                        const std::vector<std::vector<double>>& corners, double threshold, double min_run_cm,
                        double max_length_ratio = 1.6, double link_cm = 3.0, bool step_over_darts = true);

/// Mirror twins: a sleeve's front and back halves (or a left and a right piece) have nearly the
/// same outline, and the seam net cannot tell which of the two an armhole belongs to: both pairs
/// (torso, front half) and (torso, back half) claim the same armhole samples, and exclusive
/// samples would cut it into pieces shared between them. One-to-one seams join sides of equal
/// length, and twins usually differ by a few millimetres. So for every two pairs (p, q1), (p, q2)
/// whose partners q1 ≠ q2 are twins (TwinOptions::tolerance) and whose claims on p overlap
/// (min_overlap), each pair's seams are reconstructed from its evidence alone and the relative
/// length mismatch Σ|L_a − L_b| / Σ max(L_a, L_b) is computed, with every seam end allowed to move
/// to a nearby real vertex (the map's ends are only pixel-exact); when one pair's mismatch is at
/// most `exact` and the other's larger by at least `margin`, the other pair is dropped. The most
/// decisive competitions go first; a dropped pair competes no more; a pair with no seam of its own
/// is not compared. Identical copies (equal lengths) stay undecided. `perimeter_cm`, `area_cm2`:
/// per panel; `vertices`: per panel, the stored-loop positions seam ends may move to
/// (real_vertices). Returns the number of decided competitions (pairs dropped or trimmed).
/// `copies` (optional, per panel: raster::interchangeable_panels groups): with loop directions, a
/// claim on p by a copy of p (same group, loop running the same way) loses to one by a twin whose
/// loop runs the other way — a tube (a cuff, a flared cuff) joins a front and a back half, not two
/// fronts — instead of the same-direction rule.
/// `labels` (optional, per panel: stage 1's): collar pieces that are no twins compete by length
/// too (TwinOptions::collar_lengths), and a waistband may be split between the two claimants
/// (split_shared). A loser keeps its rest or share where TwinOptions::keep_remainder allows
/// (then it is trimmed, not dropped, and counted too); `context` (optional): further pairs that
/// count when asking whether another pair claims the loser's own side (the other pairs of the
/// pattern, when `evidence` is only a made pair's duel).
int resolve_twin_claims(std::vector<PairEvidence>& evidence, const std::vector<double>& perimeter_cm,
                        const std::vector<double>& area_cm2, const std::vector<std::vector<double>>& vertices,
                        const Pattern& pattern, const std::vector<Boundary>& boundaries,
                        const ReconstructOptions& reconstruct, const TwinOptions& options = {},
                        const std::vector<int>& copies = {}, const std::vector<PairEvidence>* context = nullptr,
                        const std::vector<int>& labels = {});

/// Collar pieces (stage 1's label collar) sewn each to the other's partner: where pairs (c1, n1) and
/// (c2, n2) — c1 ≠ c2 collars, n1 ≠ n2 no collars — both have lit lengths that disagree by at least
/// `mismatch` (relative to the longer) and the exchanged (c1, n2), (c2, n1) agree within
/// `agreement`, the partners are exchanged, each side keeping its own reading, each new pair the
/// stronger of the two pairs' probabilities; the most improving exchanges first, each pair
/// exchanged once. Returns the number of exchanges.
/// `groups` (optional, per panel: raster::interchangeable_panels): a copy of a panel labelled
/// collar counts as a collar too.
int exchange_collar_partners(std::vector<PairEvidence>& evidence, const std::vector<int>& labels,
                             const std::vector<int>& groups = {}, double mismatch = 0.2, double agreement = 0.1);

/// Interchangeable copies (raster::interchangeable_panels) have identical maps with every partner,
/// so a partner q's claim on its side comes once per copy and exclusive samples would hand all of it
/// to the first copy. Per group G of 2 to `max_members` copies (0: any number) and partner q ∉ G
/// with evidence for ≥ 2 copies, q goes to one copy: partners in order of their strongest claim
/// (samples of q's side ≥ threshold), each to the first copy on which its claim (the copy's side,
/// ≥ threshold) overlaps what earlier partners took by less than half (else to the least taken
/// one); q's pairs with the other copies are removed from `evidence`. Then, with `connectivity`
/// (#N × #N stage-1 probabilities), in groups of ≥ 3 copies the pairs between two copies are kept
/// only where the copies' partners are linked — the same panel, a pair with probability ≥
/// link_probability, or copies already kept so (a second pass) — once a copy has such a link: the
/// cuffs of one sleeve's two halves form a tube, not the cuffs of two sleeves. Which copy is which
/// is not in the outlines; with `clockwise` (per panel, its stored loop's direction; empty: not
/// used) the copies whose loop runs as the partner's are tried first — GarmentCode draws a sleeve's
/// back half and its cuff mirrored, clockwise, and sews a cuff to the half drawn the same way.
/// `raise_tubes`: stage 1 spreads a copy's one tube partner over all its copies; a kept tube whose
/// two copies are drawn opposite ways (when `clockwise` is given), each with one clearly strongest
/// partner outside the group (by 0.05) — these two linked as above — and neither in another such
/// tube, takes pair probability 1 − Π over the copy's copies c of (1 − connectivity), and the two
/// copies' other in-group pairs (the same maps, which would take the tube's samples) are removed.
/// `copy_slots_apart`: where the copies' strongest reading of a partner q is ≥ 2 separate runs
/// (gaps under 2 cm joined) each within 1.6× of a copy's own lit length, itself at least 40 % of
/// the copy's outline — two equal godet inserts
/// and the two V cuts of one hem — q is served first and keeps one free copy per run, each pair's
/// reading of q cleared outside its run; a copy spread so is not given to a later partner that
/// finds every copy taken (that partner keeps none). With `corners` (per panel, its corners'
/// stored-loop positions), a run of q at least 1.5 copies long is replaced by the V cuts inside
/// it, when there are two or more: three consecutive corners whose two stretches are equal to
/// 10 % and together a copy's lit length to 30 % (GarmentCode's GodetSkirt fills a hem with cuts
/// side by side, and the maps light them as one run).
/// `chained_tubes`: partners that are copies of each other (one group) are linked only as a tube
/// kept already, never by their stage-1 probability (which is alike for every pair of copies), and
/// a tube whose two copies are sewn to the two halves of such a tube is raised as above without a
/// clearly strongest partner: the cuff skirts sewn to one cuff's two halves, of four equal cuffs.
/// Returns the number of pairs removed.
int assign_interchangeable(std::vector<PairEvidence>& evidence, const std::vector<int>& group, double threshold,
                           const std::vector<std::vector<double>>& connectivity = {}, int max_members = 0,
                           double link_probability = 0.5, const std::vector<bool>& clockwise = {},
                           bool raise_tubes = false, bool copy_slots_apart = false, bool chained_tubes = false,
                           const std::vector<std::vector<double>>* corners = nullptr);

/// Per pair (a < b) made a candidate as a twin's pair: the candidate pairs (a < b) that made it.
using TwinSources = std::map<std::pair<int, int>, std::vector<std::pair<int, int>>>;

/// Stage 1 sometimes reads two twins the wrong way round with confidence (a front and a back
/// circle skirt under a bodice, a waistband's front and back: p ≥ 0.95 for the swapped pairs, under
/// the candidate threshold for the true ones), and twin claims can only decide between pairs that
/// are both candidates. Twins here: two skirt or two waistband panels by `labels` (stage 1 reads
/// torsos, trousers and sleeve halves by their cut; their twins' pairs only cost stage-2 time),
/// their perimeters and areas within `tolerance`, their loops running opposite ways (`clockwise`).
/// For every pair (a, b) at or above `threshold` whose panels are not twins, and every twin t of b
/// that is not a's twin, with (a, t) under the threshold: (a, t) gets pair_p[a][b] (both orders)
/// and is returned with (a, b) as its source.
TwinSources add_twin_candidates(std::vector<std::vector<double>>& pair_p, double threshold,
                                const std::vector<double>& perimeter_cm, const std::vector<double>& area_cm2,
                                const std::vector<bool>& clockwise, const std::vector<int>& labels, double tolerance);

/// Per panel (of n), the twin it exchanges labels with when stage 2 reads the made pairs (a made
/// pair (a, t) from (a, b) stands for "t is what stage 1 took b for"), or −1; first come first
/// served in `sources`' order, each panel exchanged with one twin at most.
std::vector<int> twin_exchanges(const TwinSources& sources, int n);

/// Each pair of `added` (the evidence of pairs add_twin_candidates made) meets the source pairs
/// still in `evidence`, in order: where its claim on the panel the two share has at least half as
/// many samples ≥ ½ as the source's, `resolve` is run on the two (resolve_twin_claims), and if only
/// the added pair is left it takes the source's place; if both are left and `resolve` changed a
/// reading (one trimmed to its rest or share, TwinOptions::keep_remainder), both stay, the added
/// pair appended. Added pairs that take no place are dropped. Returns the number of places taken
/// or shared.
int take_twin_places(std::vector<PairEvidence>& evidence, std::vector<PairEvidence> added, const TwinSources& sources,
                     const std::function<void(std::vector<PairEvidence>&)>& resolve);

/// Per panel, the lengths of the stretches between consecutive `corners` (stored-loop positions,
/// any order) around a loop of length loop_length[i]; none where a panel has no corner.
std::vector<std::vector<double>> edge_lengths(const std::vector<std::vector<double>>& corners,
                                              const std::vector<double>& loop_length);

/// Pairs of a collar and a front or back bodice (by `labels`) whose panels have an edge each of at
/// least `min_cm` with lengths within `tolerance_cm` (per panel `edge_lengths`) get pair
/// probability at least `probability`. Returns the number of pairs raised.
int believe_collars_by_edge_length(std::vector<PairEvidence>& evidence, const std::vector<int>& labels,
                                   const std::vector<std::vector<double>>& edge_lengths, double probability,
                                   double min_cm = 8.0, double tolerance_cm = 0.2);

/// Per panel, the stored-loop positions of the canonical boundary's junctions (raster/canonical.h:
/// the vertices an edge was merely split at are merged away, as a real CAD export has none) where
/// the outline turns by at least `turn_deg` — tangent-continuous junctions (GarmentCode's re-fitted
/// halves of a split curve) turn by ~0. Pass boundaries canonicalised without resampling.
std::vector<std::vector<double>> real_vertices(const std::vector<raster::CanonicalBoundary>& panels, double turn_deg);

/// The GarmentInputOptions encoded in a model's metadata (the cache header's options JSON).
raster::GarmentInputOptions input_options_from_json(const std::string& json);

/// Diagnostics only (`eval stitches --oracle-graph / --oracle-labels`): replace a stage-1 output by
/// the ground truth to see which stage loses what. A real prediction passes none.
struct OracleHints {
  /// When set: the candidate graph is exactly these unordered pairs (a < b), plus the self pairs.
  bool use_pairs = false;
  std::vector<std::pair<int, int>> pairs;
  /// When non-empty (#N, values in [0, 12) or −1 = keep the prediction): stage 2 gets these labels
  /// one-hot as its semantics.
  std::vector<int> labels;
  /// Unordered pairs (a < b) never made candidates (not with use_pairs): the two halves of a CAD
  /// bodice, which are sewn to each other only along the fold that the whole piece does not have.
  std::vector<std::pair<int, int>> excluded_pairs;
};

class Predictor {
 public:
  /// Loads both models. Throws seamnet::Error naming the file when one is missing or invalid.
  explicit Predictor(const PredictorOptions& options);
  /// Predicts the seams of `pattern` (its stitches, if any, are ignored). `oracle` applies to
  /// patterns seen as read (GarmentCode); CAD input turned on its grain lines ignores it.
  Prediction predict(const Pattern& pattern, const OracleHints* oracle = nullptr) const;
  const PredictorOptions& options() const { return options_; }
  /// "topology.pt + seam.pt" for the output's provenance field.
  std::string description() const;

 private:
  PredictorOptions options_;
  // Inference does not change the nets (eval mode, no gradients), but LibTorch's forward is not
  // const; predict may run concurrently from several threads.
  mutable nn::TopologyNet topology_{nullptr};
  mutable nn::SeamNet seam_{nullptr};
  raster::GarmentInputOptions topology_input_, seam_input_;
  nn::TopologyOutput stage1(const raster::GarmentInput& in) const;
  /// The pipeline on the geometry as given (no turn, no halves).
  /// `redrawn`: the pattern's torso and trouser pieces were mirrored to GarmentCode's convention
  /// (convention_by_labels), so their loops name front and back even though the other loop rules
  /// stay off.
  Prediction predict_as_given(const Pattern& pattern, const OracleHints* oracle, bool redrawn = false) const;
  /// predict_as_given on loops as stored (no PredictorOptions::canonical_starts).
  Prediction predict_loops_as_given(const Pattern& pattern, const OracleHints* oracle, bool redrawn) const;
  /// predict without PredictorOptions::rescale_factors.
  Prediction predict_at_scale(const Pattern& pattern, const OracleHints* oracle) const;
  /// Turned CAD input: halves where they apply, results on the input's panels. `keep_whole`
  /// (per input panel, or empty): pieces shown whole whatever their shape.
  Prediction predict_turned(const Pattern& input, double turn_deg, const std::vector<bool>& keep_whole = {}) const;
  double threshold_ = 0.5;
  /// Candidates whatever stage 1 says (joining_pairs of a first reading), for patterns of
  /// forced_panel_count_ panels: sorted (a < b) input indices.
  std::vector<std::pair<int, int>> forced_pairs_;
  size_t forced_panel_count_ = 0;
};

}  // namespace seamnet
