#pragma once
// The predictor's command-line flags, shared by `seamnet predict` and `seamnet eval stitches`:
// one declaration of each switch, so the two commands cannot drift apart.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "seamnet/predict/predictor.h"

namespace seamnet::cli {

struct PredictorFlags {
  double threshold = PredictorOptions().connectivity_threshold;
  int max_partners = PredictorOptions().max_partners;
  double resample_cm = 0;
  double min_seam_confidence = PredictorOptions().reconstruct.min_seam_confidence;
  double sure_map_confidence = PredictorOptions().reconstruct.sure_map_confidence;
  double map_threshold = PredictorOptions().reconstruct.threshold;
  double min_label_pair = PredictorOptions().min_label_pair_plausibility;
  std::string orientation = "grain";
  bool no_uncross = false;
  bool no_raise_tubes = false;
  bool no_chained_tubes = false;
  bool no_copy_slots = false;
  bool no_extend_corners = false;
  bool no_displace_copies = false;
  bool no_ring_darts = false;
  bool no_twin_shares = false;
  bool no_collar_lengths = false;
  bool no_collar_exchange = false;
  bool no_collar_ungather = false;
  bool no_alike_centres = false;
  bool no_insert_unsewn = false;
  bool no_stack_tiers = false;
  bool no_align_vertices = false;
  bool no_sharp_corners = false;
  bool no_trim_corners = false;
  bool no_trim_bleeds = false;
  bool no_self_corners = false;
  bool no_twin_probability = false;
  bool no_balance_clusters = false;
  bool share_junctions = false;
  bool no_cut_slots = false;
  bool no_short_edges = false;
  double corner_reach_cm = -1;
  bool no_twin_candidates = false;
  bool no_sides_apart = false;
  bool no_canonical_starts = false;
  double collar_edge_probability = PredictorOptions().collar_edge_probability;
  double drop_disagreeing_cm = PredictorOptions().drop_disagreeing_cm;
  std::vector<double> rescale = PredictorOptions().rescale_factors;
  bool no_twins = false, no_loop_direction = false, no_ring = false, no_ring_partners = false, no_ring_tails = false,
       no_close_junctions = false, no_groups = false, no_tubes = false, no_halves = false, no_neckline = false,
       halves_json = false, no_convention = false, no_mirror_seams = false, no_unsewn_whole = false, no_mirror_twins = false, no_rescale = false, no_rejoin = false,
       no_junction_directions = false;
};

/// The models `seamnet predict` and `seamnet eval stitches` load without --models: $SEAMNET_MODELS,
/// then models/ beside the installed tree (<exe>/../models, the build folder's parent in a
/// checkout, or <exe>/../share/seamnet/models), then ./models.
std::string default_models_dir();

/// Declares the flags on `cmd`, bound to `f` (which must outlive the parse).
void add_predictor_flags(CLI::App& cmd, PredictorFlags& f);

/// Sets the options the flags control; every other field of `po` is left as it is.
void apply_predictor_flags(const PredictorFlags& f, PredictorOptions& po);

}  // namespace seamnet::cli
