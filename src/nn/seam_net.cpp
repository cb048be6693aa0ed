#include "seamnet/nn/seam_net.h"

#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/nn/archive.h"
#include "seamnet/nn/efficientnet.h"

namespace seamnet::nn {

namespace tnn = torch::nn;
using nlohmann::json;

namespace {

constexpr const char* kOptionsKey = "seamnet.seam_net.options";
constexpr const char* kMetadataKey = "seamnet.seam_net.metadata";
constexpr const char* kFormatKey = "seamnet.seam_net.format";
constexpr int64_t kFormatVersion = 1;
constexpr int64_t kMaxNormGroups = 8;

tnn::Conv2d conv3x3(int64_t in, int64_t out, int64_t stride = 1) {
  // No bias: every convolution here is followed by a GroupNorm.
  return tnn::Conv2d(tnn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false));
}

// A convolution computed in channels-last layout, returned in NCHW (see ConvNormAct).
torch::Tensor conv_channels_last(tnn::Conv2d& conv, const torch::Tensor& x) {
  return conv->forward(x.contiguous(torch::MemoryFormat::ChannelsLast)).contiguous();
}

tnn::GroupNorm group_norm(int64_t channels, bool affine = true) {
  return tnn::GroupNorm(
      tnn::GroupNormOptions(norm_group_count(channels, kMaxNormGroups), channels).affine(affine));
}

// Linear → SiLU → Linear, hidden width = output width.
tnn::Sequential mlp(int64_t in, int64_t out) {
  return tnn::Sequential(tnn::Linear(in, out), tnn::SiLU(), tnn::Linear(out, out));
}

// [M, C, H, W] → [M, 2C]: global average and max pooling side by side.
torch::Tensor avg_max_pool(const torch::Tensor& x) {
  return torch::cat({x.mean({2, 3}), x.amax({2, 3})}, 1);
}

// mask_a of the file comment: logits off the boundary of each pair's panel a → kOffBoundaryLogit.
torch::Tensor masked(const torch::Tensor& logits, const torch::Tensor& on_boundary) {
  return logits.masked_fill(on_boundary.logical_not(), kOffBoundaryLogit);
}

// The boundary mask of every pair's panel a, [P, R, R] bool, after checking boundary's shape.
torch::Tensor pair_boundary(const torch::Tensor& boundary, const torch::Tensor& source, int64_t n,
                            int64_t r) {
  TORCH_CHECK(boundary.defined() && boundary.dim() == 3 && boundary.size(0) == n &&
                  boundary.size(1) == r && boundary.size(2) == r,
              "seam net: expected boundary [", n, ", ", r, ", ", r, "], got ",
              boundary.defined() ? boundary.sizes() : c10::IntArrayRef{});
  return boundary.index_select(0, source.to(boundary.device())).to(torch::kFloat) > 0.5;
}

void check_widths(const std::vector<int64_t>& widths, const char* what) {
  TORCH_CHECK(!widths.empty(), what, ": needs at least one width");
  for (int64_t w : widths) TORCH_CHECK(w > 0, what, ": widths must be positive");
}

// --- options ↔ JSON helpers ----------------------------------------------------------------------

// Reads `key` of object `j` into `value` when present, with a type check naming the key.
template <typename T>
void read_field(const json& j, const char* key, T& value) {
  auto it = j.find(key);
  if (it == j.end()) return;
  bool ok = false;
  if constexpr (std::is_same_v<T, bool>) {
    ok = it->is_boolean();
  } else if constexpr (std::is_integral_v<T>) {
    ok = it->is_number_integer();
  } else if constexpr (std::is_floating_point_v<T>) {
    ok = it->is_number();
  } else {  // std::vector<int64_t>
    ok = it->is_array();
    for (const auto& e : *it) ok = ok && e.is_number_integer();
  }
  SEAMNET_CHECK(ok,
                "seam net options: " << key << " has the wrong type (" << it->type_name() << ")");
  value = it->get<T>();
}

}  // namespace

std::string seam_net_options_to_json(const SeamNetOptions& o) {
  json j{{"image_channels", o.image_channels()},
         {"num_descriptors", o.num_descriptors()},
         {"num_labels", o.num_labels()},
         {"use_gnn", o.use_gnn()},
         {"use_skips", o.use_skips()},
         {"image_only", o.image_only()},
         {"use_boundary_mask", o.use_boundary_mask()},
         {"use_tangent_uniform", o.use_tangent_uniform()},
         {"widths", o.widths()},
         {"bottleneck_dim", o.bottleneck_dim()},
         {"descriptor_dim", o.descriptor_dim()},
         {"pair_dim", o.pair_dim()},
         {"edge_dim", o.edge_dim()},
         {"context_widths", o.context_widths()},
         {"gnn_layers", o.gnn_layers()},
         {"hidden_dim", o.hidden_dim()},
         {"heads", o.heads()},
         {"head_dim", o.head_dim()},
         {"ffn_mult", o.ffn_mult()},
         {"dropout", o.dropout()}};
  return j.dump();
}

SeamNetOptions seam_net_options_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("seam net options: not valid JSON: ") + e.what());
  }
  SEAMNET_CHECK(j.is_object(), "seam net options: must be a JSON object");
  static const std::set<std::string> kKnown{
      "image_channels", "num_descriptors", "num_labels", "use_gnn", "use_skips", "image_only",
      "use_boundary_mask", "use_tangent_uniform", "widths", "bottleneck_dim", "descriptor_dim",
      "pair_dim", "edge_dim", "context_widths", "gnn_layers", "hidden_dim", "heads", "head_dim",
      "ffn_mult", "dropout"};
  for (auto it = j.begin(); it != j.end(); ++it)
    SEAMNET_CHECK(kKnown.count(it.key()), "seam net options: unknown key " << it.key());
  SeamNetOptions o;
  int64_t i;
  bool b;
  double d;
  std::vector<int64_t> v;
#define SEAMNET_READ(key, var) \
  var = o.key();               \
  read_field(j, #key, var);    \
  o.key(var);
  SEAMNET_READ(image_channels, i)
  SEAMNET_READ(num_descriptors, i)
  SEAMNET_READ(num_labels, i)
  SEAMNET_READ(use_gnn, b)
  SEAMNET_READ(use_skips, b)
  SEAMNET_READ(image_only, b)
  SEAMNET_READ(use_boundary_mask, b)
  SEAMNET_READ(use_tangent_uniform, b)
  SEAMNET_READ(widths, v)
  SEAMNET_READ(bottleneck_dim, i)
  SEAMNET_READ(descriptor_dim, i)
  SEAMNET_READ(pair_dim, i)
  SEAMNET_READ(edge_dim, i)
  SEAMNET_READ(context_widths, v)
  SEAMNET_READ(gnn_layers, i)
  SEAMNET_READ(hidden_dim, i)
  SEAMNET_READ(heads, i)
  SEAMNET_READ(head_dim, i)
  SEAMNET_READ(ffn_mult, i)
  SEAMNET_READ(dropout, d)
#undef SEAMNET_READ
  return o;
}

// --- building block ------------------------------------------------------------------------------

ConvNormActImpl::ConvNormActImpl(int64_t in_channels, int64_t out_channels, int64_t stride) {
  conv_ = register_module("conv", conv3x3(in_channels, out_channels, stride));
  norm_ = register_module("norm", group_norm(out_channels));
}

torch::Tensor ConvNormActImpl::forward(const torch::Tensor& x) {
  return torch::silu(norm_->forward(conv_channels_last(conv_, x)));
}

// --- U-Net encoder -------------------------------------------------------------------------------

UNetEncoderImpl::UNetEncoderImpl(int64_t in_channels, const std::vector<int64_t>& widths,
                                 int64_t bottleneck_dim)
    : in_channels_(in_channels) {
  TORCH_CHECK(in_channels > 0 && bottleneck_dim > 0, "UNetEncoder: sizes must be positive");
  check_widths(widths, "UNetEncoder");
  int64_t in = in_channels;
  for (size_t l = 0; l < widths.size(); ++l) {
    const int64_t out = widths[l];
    blocks_.push_back(register_module(
        "level" + std::to_string(l),
        tnn::Sequential(ConvNormAct(in, out, l == 0 ? 1 : 2), ConvNormAct(out, out))));
    in = out;
  }
  bottleneck_ = register_module("bottleneck", tnn::Linear(2 * widths.back(), bottleneck_dim));
}

UNetFeatures UNetEncoderImpl::forward(const torch::Tensor& images) {
  TORCH_CHECK(
      images.dim() == 4 && images.size(1) == in_channels_ && images.size(2) == images.size(3),
      "UNetEncoder: expected images [M, ", in_channels_, ", R, R], got ", images.sizes());
  const int64_t factor = int64_t{1} << (blocks_.size() - 1);
  TORCH_CHECK(images.size(2) % factor == 0, "UNetEncoder: R = ", images.size(2),
              " must be divisible by 2^(levels - 1) = ", factor);
  UNetFeatures out;
  torch::Tensor x = images;
  for (auto& block : blocks_) {
    x = block->forward(x);
    out.levels.push_back(x);
  }
  out.bottleneck = bottleneck_->forward(avg_max_pool(x));
  return out;
}

// --- seam decoder --------------------------------------------------------------------------------

SeamDecoderImpl::SeamDecoderImpl(const std::vector<int64_t>& widths, int64_t code_dim,
                                 bool use_skips)
    : widths_(widths), code_dim_(code_dim), use_skips_(use_skips) {
  check_widths(widths, "SeamDecoder");
  TORCH_CHECK(code_dim > 0, "SeamDecoder: code_dim must be positive");
  const size_t levels = widths.size();
  for (size_t l = 0; l < levels; ++l) {
    const int64_t w = widths[l];
    const std::string s = std::to_string(l);
    const bool lowest = l + 1 == levels;
    // Skip projection: q_l (plus xy at the lowest level); without skips only xy at the lowest.
    if (use_skips || lowest) {
      const int64_t in = (use_skips ? w : 0) + (lowest ? 2 : 0);
      skip_.push_back(register_module("skip" + s, conv3x3(in, w)));
    }
    if (!lowest) {
      up_.push_back(register_module(
          "up" + s, tnn::ConvTranspose2d(
                        tnn::ConvTranspose2dOptions(widths[l + 1], w, 2).stride(2).bias(false))));
    }
    // FiLM is the affine part of this normalisation.
    norm_in_.push_back(register_module("norm_in" + s, group_norm(w, /*affine=*/false)));
    film_.push_back(register_module("film" + s, tnn::Linear(code_dim, 2 * w)));
    out_.push_back(register_module("out" + s, ConvNormAct(w, w)));
  }
  head_ = register_module("head", tnn::Conv2d(tnn::Conv2dOptions(widths[0], 1, 1)));
}

torch::Tensor SeamDecoderImpl::forward(const torch::Tensor& code,
                                       const std::vector<torch::Tensor>& levels,
                                       const torch::Tensor& source) {
  const int64_t n_levels = static_cast<int64_t>(widths_.size());
  TORCH_CHECK(static_cast<int64_t>(levels.size()) == n_levels, "SeamDecoder: expected ", n_levels,
              " feature levels, got ", levels.size());
  TORCH_CHECK(code.dim() == 2 && code.size(1) == code_dim_, "SeamDecoder: expected code [P, ",
              code_dim_, "], got ", code.sizes());
  TORCH_CHECK(source.dim() == 1 && source.size(0) == code.size(0), "SeamDecoder: expected source [",
              code.size(0), "], got ", source.sizes());
  const int64_t p = code.size(0);
  const torch::Tensor& lowest = levels.back();
  const int64_t h = lowest.size(2), w = lowest.size(3);

  // Pixel-centre coordinates of the lowest level in [−1, 1]: [1, 2, h, w].
  auto opts = lowest.options();
  torch::Tensor ys = (torch::arange(h, opts) + 0.5) * (2.0 / h) - 1.0;
  torch::Tensor xs = (torch::arange(w, opts) + 0.5) * (2.0 / w) - 1.0;
  torch::Tensor xy =
      torch::stack({xs.view({1, w}).expand({h, w}), ys.view({h, 1}).expand({h, w})}).unsqueeze(0);

  torch::Tensor x, y;
  for (int64_t l = n_levels - 1; l >= 0; --l) {
    const bool is_lowest = l == n_levels - 1;
    if (is_lowest) {
      if (use_skips_) {
        const int64_t m = lowest.size(0);
        y = conv_channels_last(skip_[l], torch::cat({lowest, xy.expand({m, 2, h, w})}, 1))
                .index_select(0, source);
      } else {
        y = skip_[0]->forward(xy).expand({p, widths_[l], h, w});
      }
    } else {
      y = up_[l]->forward(x);
      if (use_skips_) y = y + conv_channels_last(skip_[l], levels[l]).index_select(0, source);
    }
    torch::Tensor film = film_[l]->forward(code).view({p, 2, widths_[l], 1, 1});
    torch::Tensor z = torch::silu(
        torch::addcmul(film.select(1, 1), norm_in_[l]->forward(y), 1 + film.select(1, 0)));
    x = out_[l]->forward(z);
  }
  return head_->forward(x).squeeze(1);
}

// --- context encoder -----------------------------------------------------------------------------

ContextEncoderImpl::ContextEncoderImpl(int64_t in_channels, const std::vector<int64_t>& widths,
                                       int64_t out_dim) {
  TORCH_CHECK(in_channels > 0 && out_dim > 0, "ContextEncoder: sizes must be positive");
  check_widths(widths, "ContextEncoder");
  tnn::Sequential convs;
  int64_t in = in_channels;
  for (int64_t w : widths) {
    convs->push_back(ConvNormAct(in, w, /*stride=*/2));
    in = w;
  }
  convs_ = register_module("convs", convs);
  out_ = register_module("out", tnn::Linear(2 * widths.back(), out_dim));
}

torch::Tensor ContextEncoderImpl::forward(const torch::Tensor& maps) {
  return out_->forward(avg_max_pool(convs_->forward(maps)));
}

// --- edge refinement layer -----------------------------------------------------------------------

EdgeUpdateAttentionImpl::EdgeUpdateAttentionImpl(const EdgeUpdateAttentionOptions& options_)
    : options(options_) {
  TORCH_CHECK(options.edge_dim() > 0, "EdgeUpdateAttention: edge_dim must be positive");
  const int64_t f = options.edge_dim();
  node_ = register_module(
      "node", GraphAttention(GraphAttentionOptions(options.in_dim(), options.out_dim(), f)
                                 .heads(options.heads())
                                 .head_dim(options.head_dim())
                                 .ffn_mult(options.ffn_mult())
                                 .dropout(options.dropout())));
  edge_mlp_ = register_module("edge_mlp", mlp(2 * options.out_dim() + f, f));
  edge_norm_ = register_module("edge_norm", tnn::LayerNorm(tnn::LayerNormOptions({f})));
  dropout_ = register_module("dropout", tnn::Dropout(options.dropout()));
}

EdgeUpdateOutput EdgeUpdateAttentionImpl::forward(const torch::Tensor& nodes,
                                                  const torch::Tensor& edges,
                                                  const torch::Tensor& pairs) {
  TORCH_CHECK(nodes.dim() == 2 && nodes.size(1) == options.in_dim(),
              "EdgeUpdateAttention: expected nodes [N, ", options.in_dim(), "], got ",
              nodes.sizes());
  const int64_t n = nodes.size(0), f = options.edge_dim();
  const torch::Tensor checked = check_pairs(pairs, n);
  const int64_t p = checked.size(0);
  TORCH_CHECK(edges.dim() == 2 && edges.size(0) == p && edges.size(1) == f,
              "EdgeUpdateAttention: expected edges [", p, ", ", f, "], got ", edges.sizes());
  const torch::Tensor a = checked.select(1, 0).to(nodes.device());
  const torch::Tensor b = checked.select(1, 1).to(nodes.device());
  const torch::Tensor flat = a * n + b;
  TORCH_CHECK(std::get<0>(torch::_unique(flat)).numel() == p,
              "EdgeUpdateAttention: a pair occurs twice");

  // Dense edge features and adjacency of the candidate graph (zero / false elsewhere).
  torch::Tensor dense = torch::zeros({n * n, f}, edges.options()).index_copy(0, flat, edges);
  torch::Tensor adjacency =
      torch::zeros({n * n}, torch::TensorOptions().dtype(torch::kBool).device(nodes.device()))
          .index_fill(0, flat, true);
  torch::Tensor h = node_->forward(nodes, dense.view({n, n, f}), adjacency.view({n, n}));
  torch::Tensor update =
      edge_mlp_->forward(torch::cat({h.index_select(0, a), h.index_select(0, b), edges}, 1));
  return {h, edge_norm_->forward(edges + dropout_->forward(update))};
}

// --- pair utilities ------------------------------------------------------------------------------

torch::Tensor check_pairs(const torch::Tensor& pairs, int64_t num_panels) {
  TORCH_CHECK(pairs.defined() && pairs.dim() == 2 && pairs.size(1) == 2,
              "seam net: expected pairs [P, 2], got ",
              pairs.defined() ? pairs.sizes() : c10::IntArrayRef{});
  TORCH_CHECK(!pairs.is_floating_point(), "seam net: pairs must be an integer tensor");
  torch::Tensor out = pairs.to(torch::kCPU, torch::kLong).contiguous();
  if (out.numel() > 0) {
    TORCH_CHECK(out.min().item<int64_t>() >= 0 && out.max().item<int64_t>() < num_panels,
                "seam net: pair indices must be in [0, ", num_panels, ")");
  }
  return out;
}

torch::Tensor reverse_pair_index(const torch::Tensor& pairs, int64_t num_panels) {
  const torch::Tensor checked = check_pairs(pairs, num_panels);
  const int64_t p = checked.size(0);
  const auto acc = checked.accessor<int64_t, 2>();
  std::map<std::pair<int64_t, int64_t>, int64_t> row_of;
  for (int64_t k = 0; k < p; ++k) {
    TORCH_CHECK(row_of.emplace(std::make_pair(acc[k][0], acc[k][1]), k).second, "seam net: pair (",
                acc[k][0], ", ", acc[k][1], ") occurs twice");
  }
  torch::Tensor reverse = torch::empty({p}, torch::kLong);
  for (int64_t k = 0; k < p; ++k) {
    auto it = row_of.find({acc[k][1], acc[k][0]});
    TORCH_CHECK(it != row_of.end(), "seam net: pair (", acc[k][0], ", ", acc[k][1],
                ") is listed without its reverse");
    reverse[k] = it->second;
  }
  return reverse;
}

torch::Tensor complement_maps(const torch::Tensor& probs, const torch::Tensor& pairs,
                              int64_t num_panels) {
  const torch::Tensor checked = check_pairs(pairs, num_panels);
  const int64_t p = checked.size(0);
  TORCH_CHECK(probs.dim() == 3 && probs.size(0) == p, "complement_maps: expected probs [", p,
              ", R, R], got ", probs.sizes());
  std::vector<std::vector<int64_t>> rows(num_panels);
  const auto acc = checked.accessor<int64_t, 2>();
  for (int64_t k = 0; k < p; ++k) rows[acc[k][0]].push_back(k);

  // Per panel, the leave-one-out maximum from the top two values at every pixel: the best other
  // row is the second value where this row is the best one, else the best one.
  std::vector<torch::Tensor> pieces;
  std::vector<int64_t> order;
  for (const auto& r : rows) {
    if (r.size() < 2) continue;  // no other pair on this panel: J stays 0
    const int64_t k = static_cast<int64_t>(r.size());
    torch::Tensor idx = torch::tensor(r, torch::kLong).to(probs.device());
    auto [top, arg] = probs.index_select(0, idx).topk(2, /*dim=*/0);  // [2, R, R]
    torch::Tensor self = torch::arange(k, idx.options()).view({k, 1, 1});
    pieces.push_back(
        torch::where(arg[0].unsqueeze(0) == self, top[1].unsqueeze(0), top[0].unsqueeze(0)));
    order.insert(order.end(), r.begin(), r.end());
  }
  torch::Tensor out = torch::zeros_like(probs);
  if (pieces.empty()) return out;
  return out.index_copy(0, torch::tensor(order, torch::kLong).to(probs.device()),
                        torch::cat(pieces, 0));
}

// --- the network ---------------------------------------------------------------------------------

SeamEncoding SeamEncoding::narrow(int64_t start, int64_t count) const {
  SeamEncoding out;
  for (const auto& q : levels) out.levels.push_back(q.narrow(0, start, count));
  out.nodes = nodes.narrow(0, start, count);
  return out;
}

SeamNetImpl::SeamNetImpl(const SeamNetOptions& options_) : options(options_) {
  TORCH_CHECK(options.num_descriptors() > 0 && options.num_labels() > 0,
              "SeamNet: num_descriptors and num_labels must be positive");
  TORCH_CHECK(options.bottleneck_dim() > 0 && options.descriptor_dim() > 0 &&
                  options.pair_dim() > 0 && options.hidden_dim() > 0,
              "SeamNet: dims must be positive");
  const int64_t context_total = options.edge_dim() - options.pair_dim();
  TORCH_CHECK(context_total > 0 && context_total % 2 == 0,
              "SeamNet: edge_dim - pair_dim must be positive and even, got ", context_total);
  TORCH_CHECK(!options.use_gnn() || options.gnn_layers() > 0,
              "SeamNet: use_gnn needs gnn_layers > 0");
  channels_ = selected_channels(PanelEncoderOptions()
                                    .image_channels(options.image_channels())
                                    .use_boundary_mask(options.use_boundary_mask())
                                    .use_tangent_distance(options.use_tangent_uniform()));
  const int64_t c = static_cast<int64_t>(channels_.size());

  encoder_ = register_module("encoder", UNetEncoder(c, options.widths(), options.bottleneck_dim()));
  if (!options.image_only())
    descriptor_mlp_ =
        register_module("descriptor_mlp", mlp(options.num_descriptors(), options.descriptor_dim()));
  pair_mlp_ = register_module("pair_mlp", mlp(2 * node_dim(), options.pair_dim()));
  d0_ =
      register_module("d0", SeamDecoder(options.widths(), options.pair_dim(), options.use_skips()));
  // Context inputs: σ(I0(a→b)), J(a→b), boundary of a.
  context_ = register_module(
      "context", ContextEncoder(/*in_channels=*/3, options.context_widths(), context_total / 2));
  if (options.use_gnn()) {
    int64_t dim = node_dim();
    for (int64_t l = 0; l < options.gnn_layers(); ++l) {
      gnn_.push_back(
          register_module("gnn" + std::to_string(l + 1),
                          EdgeUpdateAttention(EdgeUpdateAttentionOptions(dim, options.hidden_dim(),
                                                                         options.edge_dim())
                                                  .heads(options.heads())
                                                  .head_dim(options.head_dim())
                                                  .ffn_mult(options.ffn_mult())
                                                  .dropout(options.dropout()))));
      dim = options.hidden_dim();
    }
  }
  seam_mlp_ = register_module("seam_mlp", mlp(options.edge_dim(), options.pair_dim()));
  d1_ =
      register_module("d1", SeamDecoder(options.widths(), options.pair_dim(), options.use_skips()));
}

int64_t SeamNetImpl::node_dim() const {
  return options.bottleneck_dim() +
         (options.image_only() ? 0 : options.descriptor_dim() + options.num_labels());
}

SeamEncoding SeamNetImpl::encode(const torch::Tensor& images, const torch::Tensor& descriptors,
                                 const torch::Tensor& semantics) {
  TORCH_CHECK(images.dim() == 4 && images.size(1) == options.image_channels(),
              "SeamNet: expected images [M, ", options.image_channels(), ", R, R], got ",
              images.sizes());
  const int64_t m = images.size(0);
  torch::Tensor x = images.to(torch::kFloat);
  if (static_cast<int64_t>(channels_.size()) != options.image_channels())
    x = x.index_select(1, torch::tensor(channels_, torch::kLong).to(x.device()));
  UNetFeatures features = encoder_->forward(x);
  SeamEncoding out;
  out.levels = std::move(features.levels);
  if (options.image_only()) {
    out.nodes = features.bottleneck;
    return out;
  }
  TORCH_CHECK(descriptors.defined() && descriptors.dim() == 2 && descriptors.size(0) == m &&
                  descriptors.size(1) == options.num_descriptors(),
              "SeamNet: expected descriptors [", m, ", ", options.num_descriptors(), "], got ",
              descriptors.defined() ? descriptors.sizes() : c10::IntArrayRef{});
  TORCH_CHECK(semantics.defined() && semantics.dim() == 2 && semantics.size(0) == m &&
                  semantics.size(1) == options.num_labels(),
              "SeamNet: expected semantics [", m, ", ", options.num_labels(), "], got ",
              semantics.defined() ? semantics.sizes() : c10::IntArrayRef{});
  out.nodes = torch::cat(
      {features.bottleneck, descriptor_mlp_->forward(descriptors.to(features.bottleneck.dtype())),
       semantics.to(features.bottleneck.dtype())},
      1);
  return out;
}

torch::Tensor SeamNetImpl::pair_codes(const SeamEncoding& encoding, const torch::Tensor& pairs) {
  const torch::Tensor a = pairs.select(1, 0), b = pairs.select(1, 1);
  return pair_mlp_->forward(
      torch::cat({encoding.nodes.index_select(0, a), encoding.nodes.index_select(0, b)}, 1));
}

namespace {

// Without gradients, per-pair work runs in chunks of this many pairs: the decoders' activations
// for all candidate pairs at once outgrow the CPU caches and made stage 2 superlinear in the pair
// count (bench/predict_bench, 20 panels, 86 candidates incl. 20 self pairs: stage 2 1.64 s in one
// batch, 0.38 s in chunks of 16, one thread beside a training run). Each pair is decoded on its
// own, so chunking changes no value.
constexpr int64_t kInferenceChunk = 16;

template <typename F>
torch::Tensor per_pair_chunks(int64_t p, F&& run) {
  if (torch::GradMode::is_enabled() || p <= kInferenceChunk) return run(0, p);
  std::vector<torch::Tensor> parts;
  for (int64_t s = 0; s < p; s += kInferenceChunk) parts.push_back(run(s, std::min(kInferenceChunk, p - s)));
  return torch::cat(parts, 0);
}

}  // namespace

SeamOutput SeamNetImpl::forward_encoded(const SeamEncoding& encoding, const torch::Tensor& boundary,
                                        const torch::Tensor& pairs) {
  TORCH_CHECK(!encoding.levels.empty() && encoding.nodes.defined(), "SeamNet: empty encoding");
  const int64_t n = encoding.nodes.size(0), r = encoding.levels[0].size(2);
  const auto device = encoding.nodes.device();
  const torch::Tensor reverse = reverse_pair_index(pairs, n).to(device);  // also checks the pairs
  const torch::Tensor pairs_d = check_pairs(pairs, n).to(device);
  const torch::Tensor source = pairs_d.select(1, 0);
  const torch::Tensor on_boundary = pair_boundary(boundary, source, n, r).to(device);

  const torch::Tensor f_s0 = pair_codes(encoding, pairs_d);
  const int64_t p = pairs_d.size(0);
  torch::Tensor initial = masked(per_pair_chunks(p, [&](int64_t s, int64_t len) {
                                   return d0_->forward(f_s0.narrow(0, s, len), encoding.levels, source.narrow(0, s, len));
                                 }),
                                 on_boundary);

  const torch::Tensor p0 = torch::sigmoid(initial);
  const torch::Tensor j = complement_maps(p0, pairs_d, n);
  const torch::Tensor context_in = torch::stack({p0, j, on_boundary.to(p0.dtype())}, /*dim=*/1);
  const torch::Tensor g =
      per_pair_chunks(p, [&](int64_t s, int64_t len) { return context_->forward(context_in.narrow(0, s, len)); });
  torch::Tensor edges = torch::cat({f_s0, g, g.index_select(0, reverse)}, 1);  // f_e0

  torch::Tensor h = encoding.nodes;
  for (auto& layer : gnn_) {
    EdgeUpdateOutput next = layer->forward(h, edges, pairs_d);
    h = next.nodes;
    edges = next.edges;
  }
  const torch::Tensor f_s1 = seam_mlp_->forward(edges);
  torch::Tensor logits = masked(per_pair_chunks(p, [&](int64_t s, int64_t len) {
                                  return d1_->forward(f_s1.narrow(0, s, len), encoding.levels, source.narrow(0, s, len));
                                }),
                                on_boundary);
  return {initial, logits, edges};
}

SeamOutput SeamNetImpl::forward(const torch::Tensor& images, const torch::Tensor& descriptors,
                                const torch::Tensor& semantics, const torch::Tensor& boundary,
                                const torch::Tensor& pairs) {
  return forward_encoded(encode(images, descriptors, semantics), boundary, pairs);
}

std::vector<SeamOutput> SeamNetImpl::forward_batch(
    const std::vector<SeamGarmentTensors>& garments) {
  TORCH_CHECK(!garments.empty(), "SeamNet::forward_batch: empty batch");
  std::vector<torch::Tensor> images, descriptors, semantics;
  std::vector<int64_t> counts;
  for (const auto& g : garments) {
    TORCH_CHECK(g.images.defined() && g.images.dim() == 4,
                "SeamNet::forward_batch: every garment needs images [N, C, R, R]");
    images.push_back(g.images);
    if (!options.image_only()) {
      descriptors.push_back(g.descriptors);
      semantics.push_back(g.semantics);
    }
    counts.push_back(g.images.size(0));
  }
  const bool nodes_only = options.image_only();
  const SeamEncoding all =
      encode(torch::cat(images, 0), nodes_only ? torch::Tensor() : torch::cat(descriptors, 0),
             nodes_only ? torch::Tensor() : torch::cat(semantics, 0));
  std::vector<SeamOutput> out;
  out.reserve(garments.size());
  int64_t start = 0;
  for (size_t g = 0; g < garments.size(); ++g) {
    out.push_back(
        forward_encoded(all.narrow(start, counts[g]), garments[g].boundary, garments[g].pairs));
    start += counts[g];
  }
  return out;
}

torch::Tensor SeamNetImpl::forward_pairwise(const torch::Tensor& images,
                                            const torch::Tensor& descriptors,
                                            const torch::Tensor& semantics,
                                            const torch::Tensor& boundary,
                                            const torch::Tensor& pairs) {
  const SeamEncoding encoding = encode(images, descriptors, semantics);
  const int64_t n = encoding.nodes.size(0), r = encoding.levels[0].size(2);
  const torch::Tensor pairs_d = check_pairs(pairs, n).to(encoding.nodes.device());
  const torch::Tensor source = pairs_d.select(1, 0);
  const torch::Tensor on_boundary = pair_boundary(boundary, source, n, r).to(pairs_d.device());
  return masked(d0_->forward(pair_codes(encoding, pairs_d), encoding.levels, source), on_boundary);
}

torch::Tensor SeamNetImpl::predict(const torch::Tensor& images, const torch::Tensor& descriptors,
                                   const torch::Tensor& semantics, const torch::Tensor& boundary,
                                   const torch::Tensor& pairs) {
  torch::NoGradGuard no_grad;
  const SeamEncoding encoding = encode(images, descriptors, semantics);
  const SeamOutput out = forward_encoded(encoding, boundary, pairs);
  const torch::Tensor source = check_pairs(pairs, encoding.nodes.size(0)).select(1, 0);
  const torch::Tensor on_boundary =
      pair_boundary(boundary, source, encoding.nodes.size(0), out.logits.size(1));
  return torch::sigmoid(out.logits)
      .masked_fill(on_boundary.logical_not().to(out.logits.device()), 0.0);
}

// --- loss ----------------------------------------------------------------------------------------

SeamMapLossTerms seam_map_loss(const torch::Tensor& logits, const torch::Tensor& targets,
                               const torch::Tensor& boundary, const torch::Tensor& pairs,
                               const SeamLossOptions& options) {
  TORCH_CHECK(logits.dim() == 3 && logits.size(1) == logits.size(2),
              "seam_map_loss: expected logits [P, R, R], got ", logits.sizes());
  TORCH_CHECK(targets.defined() && targets.sizes() == logits.sizes(),
              "seam_map_loss: expected targets ", logits.sizes(), ", got ",
              targets.defined() ? targets.sizes() : c10::IntArrayRef{});
  TORCH_CHECK(options.pos_weight() > 0, "seam_map_loss: pos_weight must be > 0");
  TORCH_CHECK(boundary.defined() && boundary.dim() == 3,
              "seam_map_loss: expected boundary [N, R, R]");
  const torch::Tensor checked = check_pairs(pairs, boundary.size(0));
  TORCH_CHECK(checked.size(0) == logits.size(0), "seam_map_loss: expected ", logits.size(0),
              " pairs, got ", checked.size(0));
  const torch::Tensor m =
      pair_boundary(boundary, checked.select(1, 0), boundary.size(0), logits.size(1))
          .to(logits.device());
  const torch::Tensor t = targets.to(logits.device(), logits.dtype());

  SeamMapLossTerms out;
  if (m.any().item<bool>()) {
    out.bce = torch::binary_cross_entropy_with_logits(
        logits.masked_select(m), t.masked_select(m), /*weight=*/{},
        torch::full({1}, options.pos_weight(), logits.options()), at::Reduction::Mean);
  } else {
    out.bce = logits.sum() * 0.0;
  }
  const torch::Tensor mf = m.to(logits.dtype());
  const torch::Tensor prob = torch::sigmoid(logits) * mf, target = t * mf;
  const torch::Tensor target_sum = target.sum({1, 2});
  const torch::Tensor dice =
      1 - 2 * (prob * target).sum({1, 2}) / (prob.sum({1, 2}) + target_sum + 1);
  const torch::Tensor has_seam = target_sum > 0;
  out.dice = has_seam.any().item<bool>() ? dice.masked_select(has_seam).mean() : logits.sum() * 0.0;
  out.total = options.bce_weight() * out.bce + options.dice_weight() * out.dice;
  if (options.exclusive_weight() > 0) {
    // Σ over each panel's pairs of the probabilities (and of the targets) at its boundary pixels.
    const torch::Tensor a = checked.select(1, 0).to(logits.device());
    const int64_t n = boundary.size(0);
    const torch::Tensor claimed = torch::zeros({n, logits.size(1), logits.size(2)}, logits.options())
                                      .index_add(0, a, prob);
    const torch::Tensor allowed =
        torch::zeros_like(claimed).index_add(0, a, target).clamp_min(1.0);
    const torch::Tensor on = torch::zeros_like(claimed).index_add(0, a, mf) > 0;
    out.exclusive = on.any().item<bool>() ? torch::relu(claimed - allowed).masked_select(on).mean()
                                          : logits.sum() * 0.0;
    out.total = out.total + options.exclusive_weight() * out.exclusive;
  } else {
    out.exclusive = torch::zeros({}, logits.options());
  }
  return out;
}

SeamLossOptions initial_map_loss_options(SeamLossOptions options) {
  return options.exclusive_weight(0.0);
}

SeamLossTerms seam_loss(const SeamOutput& output, const torch::Tensor& targets,
                        const torch::Tensor& boundary, const torch::Tensor& pairs,
                        const SeamLossOptions& options) {
  SeamLossTerms out;
  out.initial_maps =
      seam_map_loss(output.initial_logits, targets, boundary, pairs, initial_map_loss_options(options));
  out.final_maps = seam_map_loss(output.logits, targets, boundary, pairs, options);
  out.total = options.initial_weight() * out.initial_maps.total + out.final_maps.total;
  return out;
}

// --- save / load ---------------------------------------------------------------------------------

void save_seam_net(const SeamNet& net, const std::string& path, const std::string& metadata_json) {
  SEAMNET_CHECK(json::accept(metadata_json), path << ": seam net metadata is not valid JSON");
  torch::serialize::OutputArchive archive;
  archive.write(kFormatKey, c10::IValue(kFormatVersion));
  archive.write(kOptionsKey, c10::IValue(seam_net_options_to_json(net->options)));
  archive.write(kMetadataKey, c10::IValue(metadata_json));
  // A CUDA-trained net loads anywhere: load_seam_net remaps storages to the CPU.
  net->save(archive);
  write_archive_atomic(archive, path);
}

SeamNet load_seam_net(const std::string& path, std::string* metadata_json) {
  const std::string bytes = read_text_file(path);
  torch::serialize::InputArchive archive;
  c10::IValue format, options_json, metadata;
  try {
    archive.load_from(bytes.data(), bytes.size(), torch::kCPU);
    archive.read(kFormatKey, format);
    archive.read(kOptionsKey, options_json);
    archive.read(kMetadataKey, metadata);
  } catch (const c10::Error& e) {
    throw Error(path + ": not a seamnet seam net archive (" + e.what_without_backtrace() + ")");
  } catch (
      const std::exception& e) {  // e.g. torch::jit::ObjectAttributeError for a foreign archive
    throw Error(path + ": not a seamnet seam net archive (" + e.what() + ")");
  }
  SEAMNET_CHECK(format.isInt() && format.toInt() == kFormatVersion,
                path << ": unsupported seam net format");
  SEAMNET_CHECK(options_json.isString() && metadata.isString(),
                path << ": options or metadata entry is not a string");
  SeamNet net(seam_net_options_from_json(options_json.toStringRef()));

  load_module_checked(*net, archive, path);
  if (metadata_json) *metadata_json = metadata.toStringRef();
  return net;
}

}  // namespace seamnet::nn
