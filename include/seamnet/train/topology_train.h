#pragma once
/// Training and evaluation of the stage-1 topology network (paper §4.4) on a dataset cache.
///
/// One step: a batch of `batch` garments (shuffled per epoch with a seed derived from (seed, epoch))
/// → one CNN pass over all their panels → per garment a sampled training graph (graph_sampling.h:
/// full / noisy / top-k over the CNN embeddings) → graph layers + heads → topology_loss, averaged
/// over the batch → backward → gradient clipping (global L2 norm) → AdamW with a per-step cosine
/// learning rate (linear warm-up). After every epoch: validation on the full graph, a CSV row, the
/// resume checkpoint (`<out>.ckpt`: model, optimizer, epoch, best score) written atomically, and
/// the model itself to `<out>` when the validation score (LA + E-F1)/2 improved.
///
/// Determinism: shuffling, graph sampling and dropout are seeded from (seed, epoch), so a run
/// resumed from an epoch checkpoint continues exactly as the uninterrupted run would (up to the
/// floating-point nondeterminism of multi-threaded kernels).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "seamnet/eval/topology_metrics.h"
#include "seamnet/nn/graph_sampling.h"
#include "seamnet/nn/losses.h"
#include "seamnet/nn/topology_net.h"
#include "seamnet/raster/dataset.h"

namespace seamnet::train {

/// The network's view of one cached garment, plus its targets.
struct TopologySample {
  nn::GarmentTensors inputs;  ///< images [N, 5, R, R] (raster::kStage1Channels), descriptors, pairs
  torch::Tensor labels;       ///< [N] int64, −1 = unknown
  torch::Tensor connectivity; ///< [N, N] float {0, 1}
};
TopologySample topology_sample(const raster::CachedGarment& garment);

/// Reads a whole cache into memory (compact form; decoded per step). limit > 0: the first `limit`.
std::vector<raster::CachedGarment> load_cache(const std::string& path, int64_t limit = 0);

/// A cache path: a `.snc` file, or a folder holding `<part>.snc`.
std::string cache_file(const std::string& path, const std::string& part);

struct TopologyTrainOptions {
  std::string train_cache, val_cache;  ///< .snc files
  std::string out;                     ///< best model; also `<out>.ckpt` and `<out>.csv`
  nn::TopologyNetOptions net;
  nn::TopologyLossOptions loss = nn::TopologyLossOptions().pos_weight(2.0);
  nn::GraphSamplingOptions graphs;
  int epochs = 12;
  int batch = 2;
  double lr = 1e-4, lr_min_ratio = 0.01, weight_decay = 0.01, clip = 1.0;
  int64_t warmup_steps = 100;
  uint64_t seed = 1;
  int threads = 2;
  bool resume = false;
  int64_t train_limit = 0, val_limit = 0;  ///< > 0: use only the first N garments
  /// > 0: garments drawn per epoch (a fresh seeded draw each epoch, as `train seam --epoch-size`);
  /// 0: every training garment once.
  int64_t epoch_size = 0;
  /// Start from this topology model's weights (fresh optimiser and schedule); its network options
  /// must be the requested ones.
  std::string init_model;
  bool keep_epochs = false;  ///< also write every epoch's weights to <out stem>.epoch<N>.pt
  /// > 0: stop after the epoch during which this much wall time was spent (the schedule still
  /// assumes `epochs`; pick epochs to fit).
  double max_minutes = 0;
  bool progress = true;
};

struct TopologyTrainResult {
  int epochs_done = 0;
  int best_epoch = 0;
  double best_score = -1;
  TopologyMetrics::Scores best;
  double seconds = 0;
};

TopologyTrainResult train_topology(const TopologyTrainOptions& options);

/// Runs the net (eval mode, full graphs, no gradients) over garments and scores it. With
/// `panels_csv`, also writes one row per panel: garment id, panel index (file order), true label,
/// predicted label, its probability, and the probability of every label (for error analysis).
TopologyMetrics::Scores evaluate_topology(nn::TopologyNet& net,
                                          const std::vector<raster::CachedGarment>& garments,
                                          bool progress = false, std::ostream* panels_csv = nullptr);

}  // namespace seamnet::train
