#pragma once
/// Stage 1 of the paper (§4.2): the topology network. Per garment it predicts a semantic label for
/// every panel (12 classes, §4.2.3) and a symmetric connectivity logit for every panel pair.
///
///   images [N, C, R, R] ─ PanelEncoder (EfficientNet + MLP, ‖ descriptors) → nodes [N, 261]
///   nodes, pair features [N, N, F], adjacency [N, N] ─ 3 × GraphAttention → h [N, hidden]
///   h ─ SemanticHead → label_logits [N, 12]
///   h, pair features ─ ConnectivityHead → conn_logits [N, N] (symmetric)
///
/// Batches. Garments have different panel counts. `forward_batch` runs the CNN once on the panels
/// of all garments concatenated (the expensive part, and GroupNorm makes this exactly equal to one
/// garment at a time), then loops over garments for the graph part and the heads. No padding,
/// no masks, no cross-garment attention by construction.
///
/// Training graphs (§4.4). `encode` and `forward_graph` split the forward pass so that a trainer
/// can sample a top-k graph from the CNN embedding (`cnn_embedding(nodes)`) between the two.
///
/// Save/load. `save_topology_net` writes one torch archive holding the parameters and the options
/// as a JSON string (key "seamnet.topology_net.options"), so `load_topology_net(path)` rebuilds the
/// net from the file alone.

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "seamnet/nn/efficientnet.h"
#include "seamnet/nn/graph_attention.h"

namespace seamnet::nn {

/// All switches and widths of the topology network. Defaults are the paper's configuration at a
/// CPU-friendly CNN width.
struct TopologyNetOptions {
  // --- inputs ---
  /// Channels of the panel images (data side: mask, boundary, tangent x/y, distance).
  TORCH_ARG(int64_t, image_channels) = 5;
  /// Scalar geometric descriptors per panel (perimeter, area, bbox w/h, raster scale).
  TORCH_ARG(int64_t, num_descriptors) = 5;
  /// Explicit pair feature size F (cos θ, sin θ, 0.5(1−cos θ), best segment similarity).
  TORCH_ARG(int64_t, pair_feature_dim) = 4;
  TORCH_ARG(int64_t, num_labels) = 12;
  // --- ablations ---
  /// false: `--no-boundary-mask`, image channel 1 is removed before the CNN.
  TORCH_ARG(bool, use_boundary_mask) = true;
  /// false: `--no-tangent-distance`, image channels 2–4 are removed before the CNN.
  TORCH_ARG(bool, use_tangent_distance) = true;
  /// false: no graph attention layers; the heads read the encoder's node features directly.
  TORCH_ARG(bool, use_gnn) = true;
  /// false: no pair features anywhere (attention scores, messages, connectivity head); the weights
  /// that would read them do not exist and `pair_features` is ignored.
  TORCH_ARG(bool, use_edge_features) = true;
  // --- panel encoder ---
  /// CNN widths/depths; in_channels is derived from the channel switches.
  TORCH_ARG(EfficientNetOptions, cnn) = {};
  // --- graph attention ---
  TORCH_ARG(int64_t, gnn_layers) = 3;
  TORCH_ARG(int64_t, hidden_dim) = 256;
  TORCH_ARG(int64_t, heads) = 4;
  TORCH_ARG(int64_t, head_dim) = 64;
  TORCH_ARG(int64_t, ffn_mult) = 2;
  TORCH_ARG(bool, edge_messages) = true;
  // --- heads ---
  /// Hidden width of the semantic classifier and of the pair MLP.
  TORCH_ARG(int64_t, head_hidden) = 128;
  /// Node embeddings are projected to this size before pairs are formed (N² rows: keep it small).
  TORCH_ARG(int64_t, pair_dim) = 64;
  /// Dropout in the graph layers and the heads (the CNN has its own, cnn.dropout).
  TORCH_ARG(double, dropout) = 0.1;
};

/// Options ↔ JSON (every field, nested cnn object). from_json starts from the defaults, so files
/// written by an older version without a field still load; an unknown key or a wrong type throws
/// seamnet::Error naming the key.
std::string topology_net_options_to_json(const TopologyNetOptions& options);
TopologyNetOptions topology_net_options_from_json(const std::string& json);

/// Per-panel semantic classifier: Linear → SiLU → Dropout → Linear.
/// forward: h [N, D] → label logits [N, num_labels].
class SemanticHeadImpl : public torch::nn::Module {
 public:
  SemanticHeadImpl(int64_t in_dim, int64_t hidden, int64_t num_labels, double dropout);
  torch::Tensor forward(const torch::Tensor& h);

 private:
  torch::nn::Sequential mlp_{nullptr};
};
TORCH_MODULE(SemanticHead);

/// Pairwise connectivity predictor, symmetric by construction:
///   u_i = W_p h_i  (D → pair_dim, per node: the N² pair rows stay narrow)
///   s_ij = MLP([u_i + u_j, u_i ⊙ u_j, |u_i − u_j|, f_ij]),  logit_ij = ½ (s_ij + s_ji).
/// The node part is symmetric in (i, j); the output average also makes the logits symmetric when the
/// pair features are not (sin θ flips sign with the pair order).
/// forward: h [N, D], f [N, N, F] (undefined when F = 0) → logits [N, N], logits = logitsᵀ.
class ConnectivityHeadImpl : public torch::nn::Module {
 public:
  ConnectivityHeadImpl(int64_t in_dim, int64_t edge_dim, int64_t pair_dim, int64_t hidden,
                       double dropout);
  torch::Tensor forward(const torch::Tensor& h, const torch::Tensor& edges);

 private:
  int64_t edge_dim_ = 0;
  torch::nn::Linear project_{nullptr};
  torch::nn::Sequential mlp_{nullptr};
};
TORCH_MODULE(ConnectivityHead);

/// Predictions for one garment.
struct TopologyOutput {
  torch::Tensor label_logits;  ///< [N, num_labels]
  torch::Tensor conn_logits;   ///< [N, N], symmetric; the diagonal is computed but meaningless
  torch::Tensor node_embeddings;  ///< [N, D] what the heads read (D = hidden_dim, or 261 w/o GNN)
};

/// One garment's inputs (for forward_batch).
struct GarmentTensors {
  torch::Tensor images;         ///< [N, C, R, R] float
  torch::Tensor descriptors;    ///< [N, num_descriptors]
  torch::Tensor pair_features;  ///< [N, N, F]; may be undefined when !use_edge_features
  torch::Tensor adjacency;      ///< [N, N] bool; undefined = fully connected (inference)
};

class TopologyNetImpl : public torch::nn::Module {
 public:
  explicit TopologyNetImpl(const TopologyNetOptions& options = {});

  /// Full forward pass for one garment. See GarmentTensors for the shapes; adjacency undefined =
  /// the fully connected graph used at inference.
  TopologyOutput forward(const torch::Tensor& images, const torch::Tensor& descriptors,
                         const torch::Tensor& pair_features = {},
                         const torch::Tensor& adjacency = {});

  /// A batch of garments: one CNN pass over all panels, then one graph pass per garment.
  std::vector<TopologyOutput> forward_batch(const std::vector<GarmentTensors>& garments);

  /// Panel encoder only: images [M, C, R, R], descriptors [M, num_descriptors] → node features
  /// [M, node_dim()] (M = panels of one or several garments).
  torch::Tensor encode(const torch::Tensor& images, const torch::Tensor& descriptors);

  /// Graph layers + heads for one garment: nodes [N, node_dim()], pair_features [N, N, F],
  /// adjacency [N, N] bool or undefined.
  TopologyOutput forward_graph(const torch::Tensor& nodes, const torch::Tensor& pair_features,
                               const torch::Tensor& adjacency = {});

  /// The CNN embedding columns of node features: nodes [M, node_dim()] → [M, embed_dim].
  torch::Tensor cnn_embedding(const torch::Tensor& nodes) const;

  /// Size of the encoder's node features (embed_dim + num_descriptors, 261 by default).
  int64_t node_dim() const { return encoder_->out_dim(); }
  /// Pair feature size the layers read: pair_feature_dim, or 0 without edge features.
  int64_t edge_dim() const;

  const PanelEncoder& encoder() const { return encoder_; }
  const std::vector<GraphAttention>& gnn() const { return gnn_; }

  TopologyNetOptions options;

 private:
  PanelEncoder encoder_{nullptr};
  std::vector<GraphAttention> gnn_;
  SemanticHead semantic_{nullptr};
  ConnectivityHead connectivity_{nullptr};
};
TORCH_MODULE(TopologyNet);

/// Number of scalar parameters of a module (all of them, trainable or not).
int64_t parameter_count(const torch::nn::Module& module);

/// Writes parameters, buffers, options and a free-form metadata JSON string (the raster options the
/// net was trained with, the chosen connectivity threshold, training provenance) to `path` (via a
/// temporary file and a rename, so a failure leaves no half-written file). Throws seamnet::Error on
/// I/O failure.
void save_topology_net(const TopologyNet& net, const std::string& path,
                       const std::string& metadata_json = "{}");

/// Rebuilds a net from a file written by save_topology_net (options included), on the CPU.
/// Throws seamnet::Error when the file is missing, not such an archive, or does not match.
/// `metadata_json` (optional) receives the stored metadata, "{}" for files written without it.
TopologyNet load_topology_net(const std::string& path, std::string* metadata_json = nullptr);

}  // namespace seamnet::nn
