#include "predictor_flags.h"

#include <cstdlib>
#include <filesystem>

namespace seamnet::cli {

std::string default_models_dir() {
  if (const char* env = std::getenv("SEAMNET_MODELS")) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const std::filesystem::path& p :
         {exe.parent_path().parent_path() / "models", exe.parent_path().parent_path() / "share" / "seamnet" / "models"})
      if (std::filesystem::exists(p / "topology.pt")) return p.string();
  return "models";
}

void add_predictor_flags(CLI::App& cmd, PredictorFlags& f) {
  cmd.add_option("--threshold", f.threshold, "connectivity threshold of the candidate graph (< 0: the model's)")
      ->capture_default_str();
  cmd.add_option("--max-partners", f.max_partners, "candidate pairs: at most this many partners per panel (0: no cap)")
      ->capture_default_str();
  cmd.add_option("--min-seam-confidence", f.min_seam_confidence,
                 "seams whose confidence (mean map value of both sides × the pair's stage-1 probability) is lower are "
                 "dropped")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--sure-map-confidence", f.sure_map_confidence,
                 "seams whose maps are at least this sure (mean map value of both sides) are kept whatever the pair's "
                 "stage-1 probability (> 1: never)")
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
  cmd.add_option("--map-threshold", f.map_threshold, "a boundary sample is sewn where its seam map is at least this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--min-label-pair", f.min_label_pair,
                 "candidate pairs need at least this chance that their labels are a pair of kinds sewn together in "
                 "the training data (0: every pair)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--resample-cm", f.resample_cm, "resample boundaries into straight pieces of this length first");
  cmd.add_option("--orientation", f.orientation,
                 "grain: turn the pattern so grain lines (DXF) stand vertical, the way stage 1 is surer of; "
                 "as-read: never turn")
      ->check(CLI::IsMember({"grain", "as-read"}))
      ->capture_default_str();
  cmd.add_flag("--no-twins", f.no_twins, "leave claims of twin partners to exclusive samples (ablation)");
  cmd.add_flag("--no-twin-shares", f.no_twin_shares,
               "drop a twin's whole claim when its twin wins it, instead of keeping what it claims beyond the winner's "
               "stretch or a share of a one-piece waistband (ablation)");
  cmd.add_flag("--no-twin-probability", f.no_twin_probability,
               "keep a competition's winner at its own stage-1 pair probability instead of giving it its dropped "
               "rival's where that is higher (ablation)");
  cmd.add_flag("--no-collar-lengths", f.no_collar_lengths,
               "leave two collar pieces (not twins) claiming one neckline to exclusive samples instead of giving it to "
               "the one whose length agrees (ablation)");
  cmd.add_flag("--no-collar-exchange", f.no_collar_exchange,
               "keep collar pieces sewn each to the other's neckline with lengths that disagree, instead of exchanging "
               "their partners where the lengths then agree (ablation)");
  cmd.add_flag("--no-collar-ungather", f.no_collar_ungather,
               "keep collar seams gathered where one side stops short of a vertex or runs past one, instead of "
               "carrying it on or pulling it back onto that vertex (ablation)");
  cmd.add_flag("--no-alike-centres", f.no_alike_centres,
               "leave two alike collar or bodice pieces unsewn to each other even where a sure pair's map lights a "
               "free edge of each, such as a collar's two back halves at the centre back (ablation)");
  cmd.add_flag("--no-insert-unsewn", f.no_insert_unsewn,
               "leave a panel with no seam unsewn instead of letting it into a seam between two others whose sides it "
               "matches, such as a four-panel skirt's side panels (ablation)");
  cmd.add_flag("--no-stack-tiers", f.no_stack_tiers,
               "leave a skirt's tiers sewn as the seam maps say instead of sewing each tier's top to the hem just "
               "shorter than it (ablation)");
  cmd.add_flag("--share-junctions", f.share_junctions,
               "share a stretch sewn to two halves of one piece in proportion to the halves' lengths instead of where "
               "the maps meet, such as an asymmetric bodice's waist (as GarmentCodeData sews it; GarmentCode's "
               "mean-body set sews it at the middle)");
  cmd.add_flag("--no-sharp-corners", f.no_sharp_corners,
               "leave seam sides that run a few cm round a sharp corner, or stop a few cm short of one, where the "
               "maps put them instead of moving them onto it where the end they meet is at a corner (ablation)");
  cmd.add_flag("--no-trim-corners", f.no_trim_corners,
               "leave seam sides that both run on past sharp corners as the maps read them instead of trimming them "
               "back to the corners where the lengths then agree (ablation)");
  cmd.add_flag("--no-trim-bleeds", f.no_trim_bleeds,
               "leave seams whose two lengths agree but whose sides ran a few cm past their sharp corners as the maps "
               "read them instead of trimming them back (ablation)");
  cmd.add_flag("--no-self-corners", f.no_self_corners,
               "leave self-stitches (darts) out of the trim back to agreeing corners and the snap onto sharp "
               "corners (ablation)");
  cmd.add_flag("--no-balance-clusters", f.no_balance_clusters,
               "match a seam's clusters as the maps split them instead of letting a cluster much shorter than its "
               "partner take in its side's unmatched clusters next to it, such as a sleeve cap whose map dips in the "
               "middle (ablation)");
  cmd.add_flag("--no-align-vertices", f.no_align_vertices,
               "sew each seam in proportion to its length alone instead of vertex to vertex where both sides cross "
               "outline vertices that lie near each other, such as a trouser side seam's hip point (ablation)");
  cmd.add_flag("--no-short-edges", f.no_short_edges,
               "drop runs under the minimum length even when they snap to a whole short edge, such as a collar's tip "
               "(ablation)");
  cmd.add_flag("--no-loop-direction", f.no_loop_direction,
               "ignore GarmentCode's loop directions (fronts counter-clockwise, backs clockwise) when deciding "
               "between twins, copies and front/back labels (ablation)");
  cmd.add_flag("--no-ring", f.no_ring,
               "leave identical panels sewn among themselves (equal gores) to exclusive samples instead of sewing them "
               "in a ring (ablation)");
  cmd.add_flag("--no-ring-partners", f.no_ring_partners,
               "leave a ring's waistband or flounce sewn to one member instead of shared out along the ring (ablation)");
  cmd.add_flag("--no-ring-darts", f.no_ring_darts,
               "sharing a ring's waistband or torsos out: take only a partner's longest lit run, not the runs its "
               "darts separate (ablation)");
  cmd.add_flag("--no-ring-tails", f.no_ring_tails,
               "GarmentCode JSON: leave out the short tail seams where an armhole meets a sleeve cap off its top "
               "(ablation)");
  cmd.add_flag("--no-close-junctions", f.no_close_junctions,
               "leave band ends (collar, cuff, waistband halves) unsewn where stage 2 found no seam between them "
               "(ablation)");
  cmd.add_flag("--no-displace-copies", f.no_displace_copies,
               "closing band ends at junctions: leave an end sewn to a copy of its own panel (two collar fronts sewn "
               "to each other at both ends, like a tube) as it is instead of moving it to the band's other half "
               "(ablation)");
  cmd.add_flag("--no-group-candidates", f.no_groups,
               "leave pairs with interchangeable copies (equal cuffs) to their own stage-1 probability (ablation)");
  cmd.add_flag("--no-uncross", f.no_uncross,
               "keep a pair's two seams as reconstructed even where their junctions agree better with the partners' "
               "sides exchanged (ablation)");
  cmd.add_option("--collar-edge-probability", f.collar_edge_probability,
                 "a candidate pair of a collar and a bodice with an edge of the same length is believed at least this "
                 "much in reconstruction (0: as stage 1 says)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_flag("--no-sides-apart", f.no_sides_apart,
               "leave seams that join a left piece's twin to a right piece's as reconstructed instead of moving one end "
               "onto its panel's mirror twin (ablation)");
  cmd.add_flag("--no-canonical-starts", f.no_canonical_starts,
               "read every loop from the vertex the file starts it at instead of from its highest corner (the "
               "result then depends on where the file starts each loop; ablation)");
  cmd.add_flag("--no-raise-tubes", f.no_raise_tubes,
               "leave a tube of two equal copies (a cuff's halves) with stage 1's share of the copy's belief instead of "
               "the probability that the copy has any tube partner (ablation)");
  cmd.add_flag("--no-chained-tubes", f.no_chained_tubes,
               "link two copies' partners that are copies themselves by their stage-1 probability, instead of only as "
               "a tube kept already (four equal cuff skirts on four equal cuffs) (ablation)");
  cmd.add_flag("--no-cut-slots", f.no_cut_slots,
               "read a partner's stretch lit across several equal copies as one slot, instead of splitting it into "
               "the V cuts it holds (godet inserts in cuts side by side along a hem; ablation)");
  cmd.add_flag("--no-copy-slots", f.no_copy_slots,
               "leave equal copies that claim separate stretches of one partner (godet inserts in the V cuts of one "
               "hem) to one copy per partner instead of one copy per stretch (ablation)");
  cmd.add_flag("--no-extend-corners", f.no_extend_corners,
               "leave seam sides that stop a few cm short of a corner, or run past one, as read, instead of moving them "
               "onto it where the other side ends at a corner and the lengths then agree (ablation)");
  cmd.add_option("--corner-reach", f.corner_reach_cm,
                 "extend to corners: how far (cm) a seam end may be moved onto a corner (default 5)");
  cmd.add_flag("--no-twin-candidates", f.no_twin_candidates,
               "GarmentCode JSON: keep stage 1's candidate pairs only, instead of also reading the pair with each "
               "oppositely drawn twin of a candidate's partner, to take its place where it wins their twin claim "
               "(ablation)");
  cmd.add_flag("--no-tubes", f.no_tubes,
               "GarmentCode JSON: let a copy's claim beat an oppositely drawn twin's as any same-direction claim does, "
               "instead of joining a tube's front and back halves (ablation)");
  cmd.add_flag("--no-halves", f.no_halves,
               "CAD input: show the networks symmetric pieces whole instead of as two halves (ablation)");
  cmd.add_flag("--halves-json", f.halves_json,
               "input without grain lines (GarmentCode JSON): also show the networks symmetric pieces as two halves");
  cmd.add_flag("--no-convention", f.no_convention,
               "input drawn as seen from outside (2021 templates, SVG, CAD): leave fronts and backs as drawn instead of "
               "mirroring them to GarmentCode's (backs mirrored) by stage 1's labels (ablation)");
  cmd.add_flag("--no-unsewn-whole", f.no_unsewn_whole,
               "CAD input: keep the halves reading even where it leaves halved pieces without any seam, instead of "
               "reading those pieces again whole (ablation)");
  cmd.add_flag("--no-rescale", f.no_rescale,
               "read the pattern at its own size only, even where panels come out unsewn (instead of also at 1.3x and "
               "0.8x, keeping the reading with the fewest unsewn panels) (ablation)");
  cmd.add_option("--rescale", f.rescale,
                 "scales to read the pattern at again, in order, while panels come out unsewn (keeping the reading "
                 "with the fewest unsewn panels)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--no-rejoin", f.no_rejoin,
               "keep a reading whose seams leave the panels in separate groups, instead of reading the pattern again "
               "with the pairs that could join them as candidates (ablation)");
  cmd.add_option("--drop-disagreeing", f.drop_disagreeing_cm,
                 "drop seams up to this long (cm) whose ends disagree with the seams around them whichever way they "
                 "are joined, before band ends are closed (0: keep them)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd.add_flag("--no-junction-directions", f.no_junction_directions,
               "join every seam start to end instead of turning those whose ends agree better with their neighbours "
               "start to start (collar stands) (ablation)");
  cmd.add_flag("--no-mirror-twins", f.no_mirror_twins,
               "mirror completion between midline pieces only, not between a left piece and its right (ablation)");
  cmd.add_flag("--no-mirror-seams", f.no_mirror_seams,
               "leave a seam between two symmetric pieces without its mirror image where stage 2 found only one "
               "side (ablation)");
  cmd.add_flag("--no-neckline-rule", f.no_neckline,
               "CAD input: leave front and back bodices to stage 1 instead of the deeper neckline (ablation)");
}

void apply_predictor_flags(const PredictorFlags& f, PredictorOptions& po) {
  po.connectivity_threshold = f.threshold;
  po.max_partners = f.max_partners;
  po.resample_cm = f.resample_cm;
  po.reconstruct.min_seam_confidence = f.min_seam_confidence;
  po.reconstruct.sure_map_confidence = f.sure_map_confidence;
  po.reconstruct.threshold = f.map_threshold;
  po.min_label_pair_plausibility = f.min_label_pair;
  po.orientation = f.orientation == "as-read" ? Orientation::kAsRead : Orientation::kGrain;
  po.resolve_twins = !f.no_twins;
  po.twins.by_loop_direction = !f.no_loop_direction;
  po.twins.keep_remainder = !f.no_twin_shares;
  po.twins.winner_takes_probability = !f.no_twin_probability;
  po.twins.collar_lengths = !f.no_collar_lengths;
  po.collar_exchange = !f.no_collar_exchange;
  po.collar_ungather = !f.no_collar_ungather;
  po.alike_centres = !f.no_alike_centres;
  po.insert_unsewn = !f.no_insert_unsewn;
  po.stack_tiers = !f.no_stack_tiers;
  po.align_vertices = !f.no_align_vertices;
  po.sharp_corners = !f.no_sharp_corners;
  po.trim_corners = !f.no_trim_corners;
  po.corner_trim.trim_agreeing_bleeds = !f.no_trim_bleeds;
  po.corner_trim.self_seams = !f.no_self_corners;
  po.sharp_corner_options.self_seams = !f.no_self_corners;
  po.share_junctions = f.share_junctions;
  po.reconstruct.balance_clusters = !f.no_balance_clusters;
  po.reconstruct.short_whole_edges = !f.no_short_edges;
  po.copies_by_loop_direction = !f.no_loop_direction;
  po.labels_by_loop_direction = !f.no_loop_direction;
  po.ring_interchangeable = !f.no_ring;
  po.ring_partners = !f.no_ring_partners;
  po.ring_partner_darts = !f.no_ring_darts;
  po.ring_tails = !f.no_ring_tails;
  po.close_junctions = !f.no_close_junctions;
  po.junction_closure.displace_copies = !f.no_displace_copies;
  po.group_candidates = !f.no_groups;
  po.tubes_by_loop_direction = !f.no_tubes;
  po.split_halves = !f.no_halves;
  po.halves_without_grain = f.halves_json;
  po.convention_by_labels = !f.no_convention;
  po.front_by_neckline = !f.no_neckline;
  po.mirror_seams = !f.no_mirror_seams;
  po.symmetry.twins = !f.no_mirror_twins;
  po.rescale_factors = f.rescale;
  if (f.no_rejoin) po.rejoin_groups = false;
  po.junction_directions = !f.no_junction_directions;
  po.drop_disagreeing_cm = f.drop_disagreeing_cm;
  po.uncross_seams = !f.no_uncross;
  po.raise_tube_pairs = !f.no_raise_tubes;
  po.chained_tubes = !f.no_chained_tubes;
  po.copy_slots_apart = !f.no_copy_slots;
  po.cut_slots = !f.no_cut_slots;
  po.extend_to_corners = !f.no_extend_corners;
  if (f.corner_reach_cm >= 0) po.corner_extension.max_cm = f.corner_reach_cm;
  po.twin_candidates = !f.no_twin_candidates;
  po.sides_apart = !f.no_sides_apart;
  po.canonical_starts = !f.no_canonical_starts;
  po.collar_edge_probability = f.collar_edge_probability;
  if (f.no_rescale) po.rescale_factors.clear();
  po.unsewn_halves_whole = !f.no_unsewn_whole;
}

}  // namespace seamnet::cli
