#pragma once
/// Stage 2 of the paper (§4.3.1–4.3.4, §4.4): the seam network. For every candidate ordered panel
/// pair (a, b) of one garment it predicts a seam map on panel a's image: the boundary pixels of a
/// that are sewn to b (a = b: both sides of a self seam, e.g. a dart).
///
/// Data flow for one garment: N panels, P ordered candidate pairs, R×R images, L = widths.size()
/// U-Net levels (w_l = widths[l], level l at R/2^l), GN = GroupNorm, MLP = Linear → SiLU → Linear
/// with the hidden width equal to the output width:
///
///   images [N, 5, R, R] (0 mask, 1 boundary, 2–3 clockwise tangent, 4 uniform-scale mask)
///     └─ channel selection (ablations) → [N, C', R, R]
///   UNetEncoder   q_0 = B¹(C' → w_0),  q_l = B²(w_{l−1} → w_l)        q_l [N, w_l, R/2^l, R/2^l]
///                 Bˢ(i → o) = Conv3×3/stride s → GN → SiLU → Conv3×3 → GN → SiLU
///                 z = Linear([avgpool(q_{L−1}), maxpool(q_{L−1})])    z [N, 256]
///   nodes         f_p = [z, MLP(descriptors) (→ 64), semantics (12)]  f_p [N, 332] (image_only: z)
///   init seam     f_s0(a→b) = MLP([f_pa, f_pb])                        [P, 128]
///                 I0(a→b) = mask_a(d0(f_s0(a→b); q_a))                 [P, R, R] logits
///   complement    J(a→b) = max_{(a,c) ∈ pairs, c ≠ b} σ(I0(a→c)), 0 when a has no other pair
///   context       g(a→b) = ContextEncoder([σ(I0(a→b)), J(a→b), boundary_a])   [P, 64]
///                 f_snb(a→b) = [g(a→b), g(b→a)]                        [P, 128]
///                 f_e0 = [f_s0, f_snb]                                 [P, 256]
///   refinement    (h, f_e) ← EdgeUpdateAttention(h, f_e) × gnn_layers from h = f_p
///                                                                      → f_e1 [P, 256]
///   final seam    f_s1 = MLP(f_e1)                                     [P, 128]
///                 logits(a→b) = mask_a(d1(f_s1(a→b); q_a))             [P, R, R]
///   mask_a(x)     = x on the boundary pixels of panel a (boundary_a > 0.5), −20
///                   (kOffBoundaryLogit) elsewhere: the seam field intersected with the boundary
///                   (paper Fig. "gate").
///
/// Readings of the paper.
/// * Ordered pairs. The paper decodes I_A on q_A and I_B on q_B from one f_s(AB); we keep one
///   ordered pair per map: (a, b) decodes a's side on q_a, (b, a) decodes b's side on q_b. f_s0 is
///   not symmetric in (a, b), so the two sides get different codes. Self pairs (a, a) give both
///   sides of a self seam in one map.
/// * Complement and context (paper Fig. "occupancy"). J(a→b) is what the other pairs of a claim on
///   a's boundary. Each side is encoded in its own panel's frame together with this pair's own
///   initial map and the boundary: the encoder sees this pair's seam, the other seams and the free
///   boundary, so overlaps (one of two initial maps is wrong) and unclaimed stretches are visible.
///   (J_A, J_B) of the paper is then (g(a→b), g(b→a)); this is why the full forward needs pair
///   lists closed under reversal. The boundary enters the context encoder even with
///   use_boundary_mask = false: that ablation removes it from the encoder's image input only (the
///   outputs are masked with it anyway). Gradients flow through J and σ(I0) into d0.
/// * Pre-training (§4.4, "excludes all GNN components and focuses solely on pairwise learning";
///   Fig. caption: "decoded by a pre-trained U-Net decoder d0"). forward_pairwise returns I0: it
///   trains the U-Net encoder, the descriptor and pair MLPs and d0. The context encoder, the GNN,
///   the f_s1 MLP and d1 are then trained end to end together with the pre-trained parts.
/// * use_gnn = false: f_e1 = f_e0 (the context is still computed), d1 decodes MLP(f_e0).
///
/// SeamDecoder d(c; q_a) (d0 and d1 are two instances). The code is not reshaped into an image by
/// a Linear layer (its size would grow with R², 16.7 M weights per decoder at R = 256); it enters
/// every level by FiLM, and the lowest level gets two coordinate channels (x, y ∈ [−1, 1]) so that
/// even the no-skip decoder can draw position-dependent maps:
///
///   y_{L−1} = Conv3×3([q_{L−1}, xy])_a                (use_skips = false: Conv3×3(xy))
///   y_l     = Up_l(x_{l+1}) + Conv3×3(q_l)_a          (use_skips = false: Up_l(x_{l+1}))   l < L−1
///   x_l     = SiLU(GN(Conv3×3(SiLU(GN(y_l) ⊙ (1 + γ_l(c)) + β_l(c)))))
///   d(c; q_a) = Conv1×1(x_0)                           [R, R] (no mask yet)
///
/// with [γ_l, β_l] = Linear_l(c) (the first GN has no affine part of its own: FiLM is its affine
/// part) and Up_l = ConvTranspose2×2/2 (w_{l+1} → w_l). Adding a convolution of q_l to Up(x) is the
/// U-Net skip (concatenate, then convolve) with the convolution's Up half folded into Up_l. The
/// skip half depends on the panel only, so it runs once per panel (N, not P, images) and is
/// gathered per pair.
///
/// EdgeUpdateAttention (one refinement layer; pairs = the candidate graph):
///
///   E [N, N, F] = 0 except E[a, b] = e_ab for every candidate pair;  A[a, b] = (a, b) ∈ pairs
///   h'   = GraphAttention(h, E, A)          (node update; E in the scores and the messages)
///   e'_ab = LayerNorm(e_ab + MLP([h'_a, h'_b, e_ab]))   (edge update, MLP hidden width F)
///
/// Loss (seam_map_loss / seam_loss, exact form), per map set with logits z [P, R, R], targets
/// t ∈ {0, 1}, m_p = boundary pixels of pair p's panel a, p̂ = σ(z):
///
///   L_bce  = mean over the boundary pixels of all pairs of
///            −[w⁺ t log σ(z) + (1 − t) log(1 − σ(z))]
///   D_p    = 1 − 2 Σ_{x∈m_p} p̂ t / (Σ_{x∈m_p} p̂ + Σ_{x∈m_p} t + 1)
///   L_dice = mean of D_p over the pairs with Σ_{x∈m_p} t > 0   (0 when none has a seam)
///   S_a(x) = Σ_{p : a_p = a} p̂_p(x),  C_a(x) = max(1, Σ_{p : a_p = a} t_p(x))   (x ∈ a's boundary)
///   L_excl = mean over the boundary pixels x of every panel a of relu(S_a(x) − C_a(x))
///   L_map  = w_bce L_bce + w_dice L_dice + w_excl L_excl
///   L      = w_init L_map(initial_logits; w_excl = 0) + L_map(logits)   (w⁺ = 4, w_init = 0.5)
///
/// False candidate pairs (no seam) contribute to L_bce, which pushes their maps to empty, and to
/// L_excl. L_excl (exclusivity, w_excl = 0 by default) says that a stretch of boundary is sewn to at
/// most one partner: the maps of a panel's candidate pairs should not claim the same pixel (C_a
/// allows the few pixels where two true seams meet). It is what the overlap ratio measures. Only the
/// final maps carry it: I0 (and pre-training, which trains I0 alone) is pairwise and cannot know a
/// panel's other pairs — with the term on I0 from the first step, the maps of a first trial run
/// collapsed to empty (val Pixel Dice 0.02 after one pre-training epoch; 0.49 without it).
///
/// Batches: forward_batch runs the encoder once on the panels of all garments concatenated
/// (GroupNorm makes that equal to one garment at a time), everything after it per garment.
///
/// Save/load: save_seam_net writes one torch archive with the parameters, the options as JSON and
/// a free-form metadata JSON string (training run, data version, …).
///
/// Cost: 3.15 M parameters by default. The two decoders run once per pair at full resolution and
/// dominate the CPU time (bench/seam_bench.cpp); the 3×3 convolutions on feature maps run
/// channels-last (see ConvNormAct).

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "seamnet/nn/graph_attention.h"

namespace seamnet::nn {

/// Logit written outside the boundary mask of a pair's panel (σ(−20) ≈ 2·10⁻⁹).
constexpr double kOffBoundaryLogit = -20.0;

/// All switches and widths of the seam network. Defaults are the paper's dimensions (f_p 332,
/// f_s 128, f_e 256, two GNN layers).
struct SeamNetOptions {
  // --- inputs ---
  /// Channels of the panel images (data side: mask, boundary, tangent x/y, uniform-scale mask).
  TORCH_ARG(int64_t, image_channels) = 5;
  /// Scalar geometric descriptors per panel (perimeter, area, bbox w/h, raster scale).
  TORCH_ARG(int64_t, num_descriptors) = 5;
  /// Semantic classes (the stage-1 label probabilities are part of f_p).
  TORCH_ARG(int64_t, num_labels) = 12;
  // --- ablations ---
  /// false: `--no-gnn`, no refinement layers; d1 decodes MLP(f_e0).
  TORCH_ARG(bool, use_gnn) = true;
  /// false: `--plain-cnn`, the decoders read no encoder features q (code and coordinates only).
  TORCH_ARG(bool, use_skips) = true;
  /// true: `--image-only`, f_p = the bottleneck z (no descriptors, no semantics).
  TORCH_ARG(bool, image_only) = false;
  /// false: image channel 1 (boundary) is removed before the encoder.
  TORCH_ARG(bool, use_boundary_mask) = true;
  /// false: image channels 2–4 (tangent, uniform-scale mask) are removed before the encoder.
  TORCH_ARG(bool, use_tangent_uniform) = true;
  // --- U-Net ---
  /// Channels of the U-Net levels at R, R/2, R/4, …; R must be divisible by 2^(levels − 1).
  TORCH_ARG(std::vector<int64_t>, widths) = std::vector<int64_t>{16, 32, 64, 128};
  /// Size of z, the pooled lowest level (paper: 256).
  TORCH_ARG(int64_t, bottleneck_dim) = 256;
  /// Descriptors are mapped to this size by an MLP (paper: 64).
  TORCH_ARG(int64_t, descriptor_dim) = 64;
  // --- edges ---
  /// Size of the seam features f_s0, f_s1 that the decoders read (paper: 128).
  TORCH_ARG(int64_t, pair_dim) = 128;
  /// Size of the edge embeddings f_e = [f_s, f_snb] (paper: 256); edge_dim − pair_dim must be even
  /// and positive: each side's context g has (edge_dim − pair_dim) / 2 entries.
  TORCH_ARG(int64_t, edge_dim) = 256;
  /// Channels of the context encoder's stride-2 convolutions.
  TORCH_ARG(std::vector<int64_t>, context_widths) = std::vector<int64_t>{16, 32, 64, 64};
  // --- refinement GNN ---
  TORCH_ARG(int64_t, gnn_layers) = 2;
  /// Node width inside the GNN.
  TORCH_ARG(int64_t, hidden_dim) = 256;
  TORCH_ARG(int64_t, heads) = 4;
  TORCH_ARG(int64_t, head_dim) = 32;
  TORCH_ARG(int64_t, ffn_mult) = 2;
  /// Dropout in the GNN layers (attention output, FFN and edge-MLP residual branches).
  TORCH_ARG(double, dropout) = 0.0;
};

/// Options ↔ JSON (every field). from_json starts from the defaults, so files written without a
/// field still load; an unknown key or a wrong type throws seamnet::Error naming the key.
std::string seam_net_options_to_json(const SeamNetOptions& options);
SeamNetOptions seam_net_options_from_json(const std::string& json);

/// Conv3×3 (stride 1 or 2, no bias) → GroupNorm → SiLU, the building block of the U-Net and the
/// context encoder. The convolution runs in channels-last layout and the GroupNorm in NCHW: with
/// LibTorch 1.13 on the CPU, oneDNN's NCHW convolution with few channels at full resolution is
/// ~20× slower than its channels-last one, and channels-last GroupNorm ~5× slower than NCHW.
/// forward: x [B, in, H, W] → [B, out, ⌈H/stride⌉, ⌈W/stride⌉] (NCHW).
class ConvNormActImpl : public torch::nn::Module {
 public:
  ConvNormActImpl(int64_t in_channels, int64_t out_channels, int64_t stride = 1);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv_{nullptr};
  torch::nn::GroupNorm norm_{nullptr};
};
TORCH_MODULE(ConvNormAct);

/// Multi-level features of a batch of panels.
struct UNetFeatures {
  std::vector<torch::Tensor> levels;  ///< q_l [M, w_l, R/2^l, R/2^l], l = 0 … L−1
  torch::Tensor bottleneck;           ///< z [M, bottleneck_dim]
};

/// The U-Net encoder (see the file comment).
/// forward: images [M, in_channels, R, R], R divisible by 2^(L−1) → UNetFeatures.
class UNetEncoderImpl : public torch::nn::Module {
 public:
  UNetEncoderImpl(int64_t in_channels, const std::vector<int64_t>& widths, int64_t bottleneck_dim);
  UNetFeatures forward(const torch::Tensor& images);

 private:
  int64_t in_channels_;
  std::vector<torch::nn::Sequential> blocks_;
  torch::nn::Linear bottleneck_{nullptr};
};
TORCH_MODULE(UNetEncoder);

/// The U-Net seam decoder (see the file comment).
class SeamDecoderImpl : public torch::nn::Module {
 public:
  SeamDecoderImpl(const std::vector<int64_t>& widths, int64_t code_dim, bool use_skips);

  /// @param[in] code    [P, code_dim] one seam feature per pair.
  /// @param[in] levels  q_l [M, w_l, R/2^l, R/2^l] of M panels (without skips only their sizes are
  ///                    read).
  /// @param[in] source  [P] int64 in [0, M): the panel each row decodes on.
  /// @return unmasked logits [P, R, R].
  torch::Tensor forward(const torch::Tensor& code, const std::vector<torch::Tensor>& levels,
                        const torch::Tensor& source);

 private:
  std::vector<int64_t> widths_;
  int64_t code_dim_;
  bool use_skips_;
  // Skip projections: with skips one per level l (the lowest one reads [q, xy]); without, only the
  // lowest level's projection of xy.
  std::vector<torch::nn::Conv2d> skip_;
  std::vector<torch::nn::ConvTranspose2d> up_;
  std::vector<torch::nn::GroupNorm> norm_in_;
  std::vector<torch::nn::Linear> film_;
  std::vector<ConvNormAct> out_;
  torch::nn::Conv2d head_{nullptr};
};
TORCH_MODULE(SeamDecoder);

/// Encodes one pair's context maps: stride-2 Conv3×3 → GN → SiLU per width, then
/// Linear([avgpool, maxpool]). forward: maps [P, in_channels, R, R] → [P, out_dim].
class ContextEncoderImpl : public torch::nn::Module {
 public:
  ContextEncoderImpl(int64_t in_channels, const std::vector<int64_t>& widths, int64_t out_dim);
  torch::Tensor forward(const torch::Tensor& maps);

 private:
  torch::nn::Sequential convs_{nullptr};
  torch::nn::Linear out_{nullptr};
};
TORCH_MODULE(ContextEncoder);

struct EdgeUpdateAttentionOptions {
  EdgeUpdateAttentionOptions(int64_t in_dim, int64_t out_dim, int64_t edge_dim)
      : in_dim_(in_dim), out_dim_(out_dim), edge_dim_(edge_dim) {}
  /// Node feature size in and out.
  TORCH_ARG(int64_t, in_dim);
  TORCH_ARG(int64_t, out_dim);
  /// Edge embedding size F (kept by the layer).
  TORCH_ARG(int64_t, edge_dim);
  TORCH_ARG(int64_t, heads) = 4;
  TORCH_ARG(int64_t, head_dim) = 32;
  TORCH_ARG(int64_t, ffn_mult) = 2;
  TORCH_ARG(double, dropout) = 0.0;
};

/// Nodes and edges after one refinement layer.
struct EdgeUpdateOutput {
  torch::Tensor nodes;  ///< [N, out_dim]
  torch::Tensor edges;  ///< [P, edge_dim], rows in the order of the pairs
};

/// One edge-refinement layer: GraphAttention node update over the candidate graph with the edge
/// embeddings as edge features, then a residual edge update (exact form in the file comment).
class EdgeUpdateAttentionImpl : public torch::nn::Module {
 public:
  explicit EdgeUpdateAttentionImpl(const EdgeUpdateAttentionOptions& options);

  /// @param[in] nodes  [N, in_dim].
  /// @param[in] edges  [P, edge_dim], one row per pair.
  /// @param[in] pairs  [P, 2] int64 (a, b) in [0, N), unique; node a attends to b through e_ab.
  EdgeUpdateOutput forward(const torch::Tensor& nodes, const torch::Tensor& edges,
                           const torch::Tensor& pairs);

  const GraphAttention& node_update() const { return node_; }
  EdgeUpdateAttentionOptions options;

 private:
  GraphAttention node_{nullptr};
  torch::nn::Sequential edge_mlp_{nullptr};
  torch::nn::LayerNorm edge_norm_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(EdgeUpdateAttention);

/// Checks a candidate pair list against N panels and returns it as contiguous int64 on the CPU.
/// Throws c10::Error for a wrong shape or a panel index outside [0, N).
torch::Tensor check_pairs(const torch::Tensor& pairs, int64_t num_panels);

/// For every row (a, b) the row of (b, a) ([P] int64; a self pair is its own reverse). Throws
/// c10::Error when a pair occurs twice or its reverse is missing.
torch::Tensor reverse_pair_index(const torch::Tensor& pairs, int64_t num_panels);

/// Complement maps J(a→b) = max over the other rows (a, c), c ≠ b, of probs(a→c); 0 where panel a
/// has no other row. probs [P, R, R] (seam probabilities), pairs [P, 2] unique → J [P, R, R],
/// differentiable in probs.
torch::Tensor complement_maps(const torch::Tensor& probs, const torch::Tensor& pairs,
                              int64_t num_panels);

/// Encoder output for M panels (one garment or several concatenated).
struct SeamEncoding {
  std::vector<torch::Tensor> levels;  ///< q_l [M, w_l, R/2^l, R/2^l]
  torch::Tensor nodes;                ///< f_p [M, node_dim()]
  /// Rows [start, start + count) of every tensor (one garment of a batch).
  SeamEncoding narrow(int64_t start, int64_t count) const;
};

/// Predictions for one garment's P candidate pairs.
struct SeamOutput {
  torch::Tensor initial_logits;   ///< [P, R, R] I0 = mask_a(d0(f_s0)), −20 off a's boundary
  torch::Tensor logits;           ///< [P, R, R] mask_a(d1(f_s1)), −20 off a's boundary
  torch::Tensor edge_embeddings;  ///< [P, edge_dim] f_e1
};

/// One garment's inputs (for forward_batch).
struct SeamGarmentTensors {
  torch::Tensor images;       ///< [N, image_channels, R, R] float
  torch::Tensor descriptors;  ///< [N, num_descriptors]; may be undefined when image_only
  torch::Tensor semantics;    ///< [N, num_labels] label probabilities; undefined ok when image_only
  torch::Tensor boundary;     ///< [N, R, R] boundary masks (image channel 1), > 0.5 = boundary
  torch::Tensor pairs;        ///< [P, 2] int64 candidate ordered pairs (a, b)
};

class SeamNetImpl : public torch::nn::Module {
 public:
  explicit SeamNetImpl(const SeamNetOptions& options = {});

  /// Full forward pass for one garment (shapes as in SeamGarmentTensors). The pairs must be unique
  /// and closed under reversal ((a, b) listed ⇒ (b, a) listed); self pairs (a, a) are allowed.
  SeamOutput forward(const torch::Tensor& images, const torch::Tensor& descriptors,
                     const torch::Tensor& semantics, const torch::Tensor& boundary,
                     const torch::Tensor& pairs);

  /// A batch of garments: one encoder pass over all panels, then everything else per garment.
  std::vector<SeamOutput> forward_batch(const std::vector<SeamGarmentTensors>& garments);

  /// Pre-training forward (see the file comment): I0 = mask_a(d0(f_s0)) [P, R, R] only. The pairs
  /// need not be unique or closed under reversal.
  torch::Tensor forward_pairwise(const torch::Tensor& images, const torch::Tensor& descriptors,
                                 const torch::Tensor& semantics, const torch::Tensor& boundary,
                                 const torch::Tensor& pairs);

  /// Inference: σ(logits) [P, R, R] under NoGradGuard, exactly 0 off the boundary of each pair's
  /// panel a. Call eval() first when dropout > 0.
  torch::Tensor predict(const torch::Tensor& images, const torch::Tensor& descriptors,
                        const torch::Tensor& semantics, const torch::Tensor& boundary,
                        const torch::Tensor& pairs);

  /// Encoder + node features: images [M, C, R, R], descriptors [M, num_descriptors], semantics
  /// [M, num_labels] (both ignored, may be undefined, when image_only).
  SeamEncoding encode(const torch::Tensor& images, const torch::Tensor& descriptors,
                      const torch::Tensor& semantics);

  /// Everything after the encoder for one garment: boundary [N, R, R], pairs [P, 2] as in forward.
  SeamOutput forward_encoded(const SeamEncoding& encoding, const torch::Tensor& boundary,
                             const torch::Tensor& pairs);

  /// Size of f_p: bottleneck_dim + descriptor_dim + num_labels (332), or bottleneck_dim when
  /// image_only.
  int64_t node_dim() const;
  /// Image channels fed to the encoder, in order (e.g. {0, 2, 3, 4} without the boundary mask).
  const std::vector<int64_t>& channels() const { return channels_; }
  const std::vector<EdgeUpdateAttention>& gnn() const { return gnn_; }

  SeamNetOptions options;

 private:
  torch::Tensor pair_codes(const SeamEncoding& encoding, const torch::Tensor& pairs);

  std::vector<int64_t> channels_;
  UNetEncoder encoder_{nullptr};
  torch::nn::Sequential descriptor_mlp_{nullptr};
  torch::nn::Sequential pair_mlp_{nullptr};
  SeamDecoder d0_{nullptr}, d1_{nullptr};
  ContextEncoder context_{nullptr};
  std::vector<EdgeUpdateAttention> gnn_;
  torch::nn::Sequential seam_mlp_{nullptr};
};
TORCH_MODULE(SeamNet);

// --- loss ----------------------------------------------------------------------------------------

struct SeamLossOptions {
  /// w⁺: weight of the seam pixels in L_bce (seams cover a small part of a boundary).
  TORCH_ARG(double, pos_weight) = 4.0;
  TORCH_ARG(double, bce_weight) = 1.0;
  TORCH_ARG(double, dice_weight) = 1.0;
  /// w_init: weight of the initial maps I0 in L.
  TORCH_ARG(double, initial_weight) = 0.5;
  /// w_excl: weight of L_excl, the penalty on maps of one panel that claim the same pixel.
  TORCH_ARG(double, exclusive_weight) = 0.0;
};

/// Terms of one map set (scalars; total has the graph).
struct SeamMapLossTerms {
  torch::Tensor total, bce, dice, exclusive;
};

/// L_map of one set of logits (exact form in the file comment).
/// @param[in] logits    [P, R, R].
/// @param[in] targets   [P, R, R] {0, 1} (any dtype): a's boundary pixels sewn to b; all 0 for a
///                      false candidate pair. Pixels off a's boundary are ignored.
/// @param[in] boundary  [N, R, R] boundary masks (> 0.5), pairs [P, 2] int64 (a, b).
SeamMapLossTerms seam_map_loss(const torch::Tensor& logits, const torch::Tensor& targets,
                               const torch::Tensor& boundary, const torch::Tensor& pairs,
                               const SeamLossOptions& options = {});

/// The loss options for the pairwise initial maps I0 (seam_loss, pre-training): `options` with
/// w_excl = 0, since I0 cannot see a panel's other pairs.
SeamLossOptions initial_map_loss_options(SeamLossOptions options);

/// The terms of L for one garment.
struct SeamLossTerms {
  torch::Tensor total;
  SeamMapLossTerms initial_maps;  ///< of initial_logits (weighted by initial_weight in total)
  SeamMapLossTerms final_maps;    ///< of logits
};

/// L = w_init L_map(initial_logits) + L_map(logits); arguments as in seam_map_loss.
SeamLossTerms seam_loss(const SeamOutput& output, const torch::Tensor& targets,
                        const torch::Tensor& boundary, const torch::Tensor& pairs,
                        const SeamLossOptions& options = {});

// --- save / load ---------------------------------------------------------------------------------

/// Writes parameters, buffers, options and `metadata_json` (must be valid JSON) to `path` via a
/// temporary file and a rename. Throws seamnet::Error on invalid metadata or I/O failure.
void save_seam_net(const SeamNet& net, const std::string& path,
                   const std::string& metadata_json = "{}");

/// Rebuilds a net from a file written by save_seam_net, on the CPU, checking every tensor's shape;
/// the stored metadata goes to *metadata_json when given. Throws seamnet::Error when the file is
/// missing, not such an archive, or does not match its options.
SeamNet load_seam_net(const std::string& path, std::string* metadata_json = nullptr);

}  // namespace seamnet::nn
