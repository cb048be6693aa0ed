#pragma once
/// From predicted seams back to a GarmentCode pattern the GarmentCode tools can load (issue 6 §4):
/// the input's panels (names, placement, vertex order and loop direction kept) with a vertex
/// inserted wherever a seam starts or ends inside an edge — curves split exactly — and `stitches`
/// as whole-edge pairs. A seam whose sides hold different numbers of edges is cut at the partners
/// of every vertex inside it, so each piece is one edge on each side (one-to-many seams become
/// several stitches). A top-level `seamnet` object carries what GarmentCode has no field for.

#include <string>
#include <vector>

#include "seamnet/seams/seam.h"

namespace seamnet {

struct StitchWriterOptions {
  /// A seam end closer than this to an existing vertex uses that vertex (cm).
  double snap_cm = 0.05;
};

/// Extra predictions written into the `seamnet` block.
struct PredictionInfo {
  std::vector<int> labels;                       ///< per panel, −1 unknown (may be empty)
  std::vector<double> label_confidence;          ///< per panel (may be empty)
  std::vector<std::vector<double>> connectivity; ///< #P by #P probabilities (may be empty)
  std::string model;                             ///< what produced the prediction
  /// Counter-clockwise turn (degrees) the networks saw the pattern under (Prediction::turn_deg);
  /// written as `turn_deg` when not 0. The output geometry is the input's, unturned.
  double turn_deg = 0;
};

struct StitchedPattern {
  Pattern pattern;            ///< input geometry with split edges and the new stitches
  std::vector<Seam> seams;    ///< the seams, positions unchanged (splitting keeps arc lengths)
};

/// Inserts the seam ends as vertices and writes the seams as stitches. Existing stitches of the
/// input are dropped. Throws seamnet::Error when two seams claim the same edge.
StitchedPattern apply_seams(const Pattern& input, const std::vector<Seam>& seams,
                            const StitchWriterOptions& options = {});

/// The `seamnet` block: per panel label and confidence, per pair connectivity probability, per
/// seam both intervals (panel, from_cm, to_cm along the stored loop from the start of edge 0),
/// direction, type, gathering and confidence.
Json seamnet_block(const StitchedPattern& stitched, const PredictionInfo& info);

/// GarmentCode JSON (current dialect, cm) with the `seamnet` block added.
Json to_stitched_json(const StitchedPattern& stitched, const PredictionInfo& info);

}  // namespace seamnet
