#pragma once
/// Training and evaluation of the stage-2 seam network (paper §4.4) on a dataset cache.
///
/// Candidate pairs of a garment (seam_sample): every ordered pair with a ground-truth seam (self
/// pairs included), plus sampled false pairs — round(false_pair_ratio · #GT unordered pairs)
/// unordered pairs of different panels without a seam (both orders) and up to `false_self_pairs`
/// self pairs (a, a) of panels without a self seam — so that the network learns to leave maps of
/// pairs that are not sewn empty (at inference the graph comes from stage 1 and contains some).
/// Semantics: the ground-truth one-hot labels in training (uniform for unknown labels), or given
/// probabilities (stage-1 predictions) in evaluation.
///
/// Training as at inference (`SeamTrainOptions::stage1_model`, `train seam --stage1-model`): a trained
/// topology net is run once over every training garment before the first epoch; its label
/// probabilities become the semantics, and every pair it connects with probability ≥
/// `stage1_threshold` but that has no seam becomes a false candidate pair in every epoch (the random
/// ones of false_pair_ratio are drawn from the remaining pairs). These are the hard negatives that
/// inference meets — such as the mirrored twin of the true partner (the left sleeve half for the
/// right armhole) — which random false pairs rarely are. Validation keeps GT semantics and random false
/// pairs, so the per-epoch scores stay comparable across runs.
///
/// Two phases in one run (§4.4): `pretrain_epochs` of pairwise training (SeamNet::forward_pairwise,
/// the loss on the initial maps I0 only; no GNN), then `epochs` of end-to-end fine-tuning
/// (SeamNet::forward, seam_loss on I0 and the final maps). Each phase has its own cosine schedule.
/// After every epoch: validation (SeamMetrics on the val garments with their GT pairs and seeded
/// false pairs; I0 during pre-training), a CSV row, the resume checkpoint `<out>.ckpt`, and the
/// model to `<out>` when the fine-tuning validation score (arc Dice − overlap ratio) improved
/// (pre-training epochs never overwrite `<out>`: their maps are not the final ones).
/// Seeds as in topology_train.h: from (seed, epoch), so resuming at an epoch boundary continues the
/// same run.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "seamnet/eval/seam_metrics.h"
#include "seamnet/nn/seam_net.h"
#include "seamnet/raster/dataset.h"

namespace seamnet::train {

struct SeamSampleOptions {
  double false_pair_ratio = 0.5;
  int false_self_pairs = 2;
};

/// The seam network's view of one cached garment, its candidate pairs and their targets.
struct SeamSample {
  nn::SeamGarmentTensors inputs;  ///< images [N, 5, R, R] (raster::kStage2Channels), …, pairs [P, 2]
  torch::Tensor targets;          ///< [P, R, R] float {0, 1}
  std::vector<uint8_t> has_truth; ///< #P: 1 for a GT pair
  std::vector<int> seam_index;    ///< #P: index into garment.seams, −1 for a false pair
};

/// rng == nullptr: GT pairs only. semantics undefined: GT one-hot. hard_pairs (used only with rng):
/// unordered pairs (a < b) added, both orders, as false pairs when they have no GT seam; they come
/// before the random false pairs, which are drawn from the pairs neither GT nor hard.
SeamSample seam_sample(const raster::CachedGarment& garment, std::mt19937* rng,
                       const SeamSampleOptions& options = {}, const torch::Tensor& semantics = {},
                       const std::vector<std::pair<int, int>>& hard_pairs = {});

/// Stage 1's view of a cached garment, for training stage 2 as at inference.
struct Stage1View {
  torch::Tensor semantics;                     ///< [N, 12] label probabilities
  std::vector<std::pair<int, int>> candidates;  ///< unordered pairs a < b with probability ≥ threshold
};

/// Runs the topology model (eval mode, no gradients) over the garments. Throws seamnet::Error when
/// the model cannot be read or was trained on other raster options than `raster_options_json`
/// (the cache header's).
std::vector<Stage1View> stage1_views(const std::string& topology_model, const std::vector<raster::CachedGarment>& garments,
                                     double threshold, const std::string& raster_options_json, bool progress = false);

/// Pixel index (row·R + col) of every boundary sample of panel i: the pixel under the sample's
/// image position, or the nearest boundary pixel of its 3 × 3 neighbourhood.
std::vector<int> sample_pixels(const raster::CachedGarment& garment, int panel);

/// Observations (eval/seam_metrics.h) of one garment's maps: probs [P, R, R].
std::vector<SeamMapObservation> observe_maps(const raster::CachedGarment& garment, const SeamSample& sample,
                                             const torch::Tensor& probs);

struct SeamTrainOptions {
  std::string train_cache, val_cache, out;
  nn::SeamNetOptions net;
  nn::SeamLossOptions loss;
  SeamSampleOptions sampling;
  int pretrain_epochs = 1, epochs = 3;
  int batch = 2;
  double lr = 1e-3, lr_min_ratio = 0.01, weight_decay = 0.01, clip = 1.0;
  int64_t warmup_steps = 50;
  uint64_t seed = 1;
  int threads = 2;
  bool resume = false;
  /// Non-empty: start from this model file's weights (a warm restart: fresh optimiser and
  /// learning-rate schedule). Its options must equal `net`; ignored when resuming a checkpoint.
  std::string init_model;
  /// Non-empty: train as at inference with this topology model (see the top of this header).
  std::string stage1_model;
  double stage1_threshold = 0.3;
  int64_t train_limit = 0, val_limit = 0;
  /// > 0: an epoch is this many garments drawn without replacement (seeded per epoch) instead of
  /// the whole training set, so that validation, checkpoints and resume points come often on a CPU.
  int64_t epoch_size = 0;
  /// > 0: garments with rare seams are drawn more often (rare_seam_weights with this power);
  /// 0: uniformly.
  double oversample_rare = 0;
  double oversample_cap = 4;  ///< no garment weighs more than this
  /// Weight of drawing a made copy of a garment (`dataset build --joined` / `--cuts`: an id with
  /// "#") relative to a garment as drawn, multiplying the rare-seam weight; 1: no difference.
  double copy_weight = 1;
  double max_minutes = 0;
  /// Also write every fine-tuning epoch's weights to <out stem>.epoch<N>.pt (same metadata as the
  /// best file), so that epochs can be compared end to end, where the validation score above is
  /// only a proxy.
  bool keep_epochs = false;
  bool progress = true;
};

/// Per garment, the weight of drawing it: over its seams' pairs of panel labels (unordered, the
/// ground-truth labels of the cache), the largest (f_max / f)^power, where f is the number of
/// garments with a seam of that label pair and f_max that of the most common pair, at most `cap`
/// (a pair seen once would otherwise outweigh everything). power 0: all 1.
std::vector<double> rare_seam_weights(const std::vector<raster::CachedGarment>& garments, double power,
                                      double cap = 4);

/// Per garment, `copy_weight` for made copies (an id containing '#': `<id>#joined`, `<id>#cut`)
/// and 1 for garments as drawn.
std::vector<double> copy_weights(const std::vector<raster::CachedGarment>& garments, double copy_weight);

struct SeamTrainResult {
  int epochs_done = 0, best_epoch = 0;
  double best_score = -1;
  SeamMetrics::Scores best;
  double seconds = 0;
};

SeamTrainResult train_seam(const SeamTrainOptions& options);

/// Scores the net on garments (eval mode, no gradients). pairwise: the initial maps I0 of
/// forward_pairwise (pre-training) instead of the full forward. false_pairs: add seeded false
/// candidate pairs (sampling options) so the empty rate is measured. stage1 (#garments, optional):
/// its label probabilities as the semantics instead of the GT one-hot labels, as at inference
/// (the pairs stay the GT ones plus the seeded false ones).
SeamMetrics::Scores evaluate_seam(nn::SeamNet& net, const std::vector<raster::CachedGarment>& garments,
                                  bool pairwise = false, bool false_pairs = true,
                                  const SeamSampleOptions& sampling = {}, bool progress = false,
                                  const std::vector<Stage1View>* stage1 = nullptr);

}  // namespace seamnet::train
