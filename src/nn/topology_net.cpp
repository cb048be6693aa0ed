#include "seamnet/nn/topology_net.h"

#include <nlohmann/json.hpp>

#include <map>
#include <set>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/nn/archive.h"

namespace seamnet::nn {

namespace tnn = torch::nn;
using nlohmann::json;

// --- options ↔ JSON ------------------------------------------------------------------------------

namespace {

constexpr const char* kOptionsKey = "seamnet.topology_net.options";
constexpr const char* kFormatKey = "seamnet.topology_net.format";
constexpr const char* kMetadataKey = "seamnet.topology_net.metadata";
constexpr int64_t kFormatVersion = 1;

json cnn_to_json(const EfficientNetOptions& o) {
  return json{{"width_mult", o.width_mult()},
              {"depth_mult", o.depth_mult()},
              {"num_stages", o.num_stages()},
              {"embed_dim", o.embed_dim()},
              {"mlp_hidden", o.mlp_hidden()},
              {"se_ratio", o.se_ratio()},
              {"norm", o.norm() == NormKind::kBatchNorm ? "batch" : "group"},
              {"max_norm_groups", o.max_norm_groups()},
              {"dropout", o.dropout()}};
}

// Reads `key` of object `j` into `value` when present, with a type check naming the key.
template <typename T>
void read_field(const json& j, const std::string& path, const char* key, T& value) {
  auto it = j.find(key);
  if (it == j.end()) return;
  bool ok = false;
  if constexpr (std::is_same_v<T, bool>) ok = it->is_boolean();
  else if constexpr (std::is_integral_v<T>) ok = it->is_number_integer();
  else if constexpr (std::is_floating_point_v<T>) ok = it->is_number();
  else ok = it->is_string();
  SEAMNET_CHECK(ok, "topology net options: " << path << key << " has the wrong type ("
                                              << it->type_name() << ")");
  value = it->get<T>();
}

void check_keys(const json& j, const std::string& path, const std::set<std::string>& known) {
  SEAMNET_CHECK(j.is_object(), "topology net options: " << (path.empty() ? "<root>" : path)
                                                         << " must be an object");
  for (auto it = j.begin(); it != j.end(); ++it)
    SEAMNET_CHECK(known.count(it.key()), "topology net options: unknown key " << path << it.key());
}

EfficientNetOptions cnn_from_json(const json& j) {
  check_keys(j, "cnn.",
             {"width_mult", "depth_mult", "num_stages", "embed_dim", "mlp_hidden", "se_ratio",
              "norm", "max_norm_groups", "dropout"});
  EfficientNetOptions o;
  double d;
  int64_t i;
  std::string s;
#define SEAMNET_READ(key, var)           \
  var = o.key();                         \
  read_field(j, "cnn.", #key, var);      \
  o.key(var);
  SEAMNET_READ(width_mult, d)
  SEAMNET_READ(depth_mult, d)
  SEAMNET_READ(num_stages, i)
  SEAMNET_READ(embed_dim, i)
  SEAMNET_READ(mlp_hidden, i)
  SEAMNET_READ(se_ratio, d)
  SEAMNET_READ(max_norm_groups, i)
  SEAMNET_READ(dropout, d)
#undef SEAMNET_READ
  s = o.norm() == NormKind::kBatchNorm ? "batch" : "group";
  read_field(j, "cnn.", "norm", s);
  SEAMNET_CHECK(s == "group" || s == "batch",
                "topology net options: cnn.norm must be \"group\" or \"batch\", got \"" << s << "\"");
  o.norm(s == "batch" ? NormKind::kBatchNorm : NormKind::kGroupNorm);
  return o;
}

}  // namespace

std::string topology_net_options_to_json(const TopologyNetOptions& o) {
  json j{{"image_channels", o.image_channels()},
         {"num_descriptors", o.num_descriptors()},
         {"pair_feature_dim", o.pair_feature_dim()},
         {"num_labels", o.num_labels()},
         {"use_boundary_mask", o.use_boundary_mask()},
         {"use_tangent_distance", o.use_tangent_distance()},
         {"use_gnn", o.use_gnn()},
         {"use_edge_features", o.use_edge_features()},
         {"cnn", cnn_to_json(o.cnn())},
         {"gnn_layers", o.gnn_layers()},
         {"hidden_dim", o.hidden_dim()},
         {"heads", o.heads()},
         {"head_dim", o.head_dim()},
         {"ffn_mult", o.ffn_mult()},
         {"edge_messages", o.edge_messages()},
         {"head_hidden", o.head_hidden()},
         {"pair_dim", o.pair_dim()},
         {"dropout", o.dropout()}};
  return j.dump();
}

TopologyNetOptions topology_net_options_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(std::string("topology net options: not valid JSON: ") + e.what());
  }
  check_keys(j, "",
             {"image_channels", "num_descriptors", "pair_feature_dim", "num_labels",
              "use_boundary_mask", "use_tangent_distance", "use_gnn", "use_edge_features", "cnn",
              "gnn_layers", "hidden_dim", "heads", "head_dim", "ffn_mult", "edge_messages",
              "head_hidden", "pair_dim", "dropout"});
  TopologyNetOptions o;
  int64_t i;
  bool b;
  double d;
#define SEAMNET_READ(key, var)      \
  var = o.key();                    \
  read_field(j, "", #key, var);     \
  o.key(var);
  SEAMNET_READ(image_channels, i)
  SEAMNET_READ(num_descriptors, i)
  SEAMNET_READ(pair_feature_dim, i)
  SEAMNET_READ(num_labels, i)
  SEAMNET_READ(use_boundary_mask, b)
  SEAMNET_READ(use_tangent_distance, b)
  SEAMNET_READ(use_gnn, b)
  SEAMNET_READ(use_edge_features, b)
  SEAMNET_READ(gnn_layers, i)
  SEAMNET_READ(hidden_dim, i)
  SEAMNET_READ(heads, i)
  SEAMNET_READ(head_dim, i)
  SEAMNET_READ(ffn_mult, i)
  SEAMNET_READ(edge_messages, b)
  SEAMNET_READ(head_hidden, i)
  SEAMNET_READ(pair_dim, i)
  SEAMNET_READ(dropout, d)
#undef SEAMNET_READ
  if (j.contains("cnn")) o.cnn(cnn_from_json(j["cnn"]));
  return o;
}

// --- heads ---------------------------------------------------------------------------------------

SemanticHeadImpl::SemanticHeadImpl(int64_t in_dim, int64_t hidden, int64_t num_labels,
                                   double dropout) {
  mlp_ = register_module("mlp", tnn::Sequential(tnn::Linear(in_dim, hidden), tnn::SiLU(),
                                                tnn::Dropout(dropout),
                                                tnn::Linear(hidden, num_labels)));
}

torch::Tensor SemanticHeadImpl::forward(const torch::Tensor& h) { return mlp_->forward(h); }

ConnectivityHeadImpl::ConnectivityHeadImpl(int64_t in_dim, int64_t edge_dim, int64_t pair_dim,
                                           int64_t hidden, double dropout)
    : edge_dim_(edge_dim) {
  project_ = register_module("project", tnn::Linear(in_dim, pair_dim));
  mlp_ = register_module("mlp", tnn::Sequential(tnn::Linear(3 * pair_dim + edge_dim, hidden),
                                                tnn::SiLU(), tnn::Dropout(dropout),
                                                tnn::Linear(hidden, hidden), tnn::SiLU(),
                                                tnn::Linear(hidden, 1)));
}

torch::Tensor ConnectivityHeadImpl::forward(const torch::Tensor& h, const torch::Tensor& edges) {
  const torch::Tensor u = project_->forward(h);
  const int64_t n = u.size(0), d = u.size(1);
  torch::Tensor hi = u.unsqueeze(1).expand({n, n, d});
  torch::Tensor hj = u.unsqueeze(0).expand({n, n, d});
  std::vector<torch::Tensor> parts{hi + hj, hi * hj, (hi - hj).abs()};
  if (edge_dim_ > 0) {
    TORCH_CHECK(edges.defined() && edges.dim() == 3 && edges.size(0) == n && edges.size(1) == n &&
                    edges.size(2) == edge_dim_,
                "ConnectivityHead: expected pair features [", n, ", ", n, ", ", edge_dim_, "]");
    parts.push_back(edges.to(h.dtype()));
  }
  torch::Tensor s = mlp_->forward(torch::cat(parts, -1)).squeeze(-1);  // [N, N]
  return 0.5 * (s + s.transpose(0, 1));
}

// --- the network ---------------------------------------------------------------------------------

TopologyNetImpl::TopologyNetImpl(const TopologyNetOptions& options_) : options(options_) {
  TORCH_CHECK(options.num_labels() > 0, "TopologyNet: num_labels must be > 0");
  TORCH_CHECK(options.pair_feature_dim() >= 0, "TopologyNet: pair_feature_dim must be ≥ 0");
  TORCH_CHECK(!options.use_gnn() || options.gnn_layers() > 0,
              "TopologyNet: use_gnn needs gnn_layers > 0");
  encoder_ = register_module("encoder", PanelEncoder(PanelEncoderOptions()
                                                         .image_channels(options.image_channels())
                                                         .use_boundary_mask(options.use_boundary_mask())
                                                         .use_tangent_distance(
                                                             options.use_tangent_distance())
                                                         .num_descriptors(options.num_descriptors())
                                                         .cnn(options.cnn())));
  int64_t dim = encoder_->out_dim();
  if (options.use_gnn()) {
    for (int64_t l = 0; l < options.gnn_layers(); ++l) {
      gnn_.push_back(register_module(
          "gat" + std::to_string(l + 1),
          GraphAttention(GraphAttentionOptions(dim, options.hidden_dim(), edge_dim())
                             .heads(options.heads())
                             .head_dim(options.head_dim())
                             .ffn_mult(options.ffn_mult())
                             .edge_messages(options.edge_messages())
                             .dropout(options.dropout()))));
      dim = options.hidden_dim();
    }
  }
  semantic_ = register_module(
      "semantic", SemanticHead(dim, options.head_hidden(), options.num_labels(), options.dropout()));
  connectivity_ = register_module(
      "connectivity", ConnectivityHead(dim, edge_dim(), options.pair_dim(), options.head_hidden(),
                                       options.dropout()));
}

int64_t TopologyNetImpl::edge_dim() const {
  return options.use_edge_features() ? options.pair_feature_dim() : 0;
}

torch::Tensor TopologyNetImpl::encode(const torch::Tensor& images,
                                      const torch::Tensor& descriptors) {
  return encoder_->forward(images, descriptors);
}

torch::Tensor TopologyNetImpl::cnn_embedding(const torch::Tensor& nodes) const {
  return nodes.narrow(1, 0, encoder_->embed_dim());
}

TopologyOutput TopologyNetImpl::forward_graph(const torch::Tensor& nodes,
                                              const torch::Tensor& pair_features,
                                              const torch::Tensor& adjacency) {
  TORCH_CHECK(nodes.dim() == 2 && nodes.size(1) == node_dim(), "TopologyNet: expected nodes [N, ",
              node_dim(), "], got ", nodes.sizes());
  const int64_t n = nodes.size(0);
  torch::Tensor edges;
  if (edge_dim() > 0) {
    TORCH_CHECK(pair_features.defined() && pair_features.dim() == 3 &&
                    pair_features.size(0) == n && pair_features.size(1) == n &&
                    pair_features.size(2) == edge_dim(),
                "TopologyNet: expected pair_features [", n, ", ", n, ", ", edge_dim(), "], got ",
                pair_features.defined() ? pair_features.sizes() : c10::IntArrayRef{});
    edges = pair_features.to(nodes.dtype());
  }
  torch::Tensor h = nodes;
  if (!gnn_.empty()) {
    const torch::Tensor mask = normalize_adjacency(adjacency, n, nodes.device());
    for (auto& layer : gnn_) h = layer->forward(h, edges, mask);
  }
  return TopologyOutput{semantic_->forward(h), connectivity_->forward(h, edges), h};
}

TopologyOutput TopologyNetImpl::forward(const torch::Tensor& images,
                                        const torch::Tensor& descriptors,
                                        const torch::Tensor& pair_features,
                                        const torch::Tensor& adjacency) {
  return forward_graph(encode(images, descriptors), pair_features, adjacency);
}

std::vector<TopologyOutput> TopologyNetImpl::forward_batch(
    const std::vector<GarmentTensors>& garments) {
  TORCH_CHECK(!garments.empty(), "TopologyNet::forward_batch: empty batch");
  std::vector<torch::Tensor> images, descriptors;
  std::vector<int64_t> counts;
  for (const auto& g : garments) {
    TORCH_CHECK(g.images.defined() && g.images.dim() == 4,
                "TopologyNet::forward_batch: every garment needs images [N, C, R, R]");
    images.push_back(g.images);
    if (options.num_descriptors() > 0) descriptors.push_back(g.descriptors);
    counts.push_back(g.images.size(0));
  }
  torch::Tensor nodes = encode(torch::cat(images, 0),
                               descriptors.empty() ? torch::Tensor() : torch::cat(descriptors, 0));
  std::vector<TopologyOutput> out;
  out.reserve(garments.size());
  int64_t start = 0;
  for (size_t g = 0; g < garments.size(); ++g) {
    out.push_back(forward_graph(nodes.narrow(0, start, counts[g]), garments[g].pair_features,
                                garments[g].adjacency));
    start += counts[g];
  }
  return out;
}

// --- utilities, save/load ------------------------------------------------------------------------

int64_t parameter_count(const torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

void save_topology_net(const TopologyNet& net, const std::string& path, const std::string& metadata_json) {
  torch::serialize::OutputArchive archive;
  archive.write(kFormatKey, c10::IValue(kFormatVersion));
  archive.write(kOptionsKey, c10::IValue(topology_net_options_to_json(net->options)));
  archive.write(kMetadataKey, c10::IValue(metadata_json));
  // A CUDA-trained net loads anywhere: load_topology_net remaps storages to the CPU.
  net->save(archive);
  write_archive_atomic(archive, path);
}

TopologyNet load_topology_net(const std::string& path, std::string* metadata_json) {
  const std::string bytes = read_text_file(path);
  torch::serialize::InputArchive archive;
  c10::IValue format, options_json;
  try {
    archive.load_from(bytes.data(), bytes.size(), torch::kCPU);
    archive.read(kFormatKey, format);
    archive.read(kOptionsKey, options_json);
  } catch (const c10::Error& e) {
    throw Error(path + ": not a seamnet topology net archive (" + e.what_without_backtrace() + ")");
  } catch (const std::exception& e) {  // e.g. torch::jit::ObjectAttributeError for a foreign archive
    throw Error(path + ": not a seamnet topology net archive (" + e.what() + ")");
  }
  SEAMNET_CHECK(format.isInt() && format.toInt() == kFormatVersion,
                path << ": unsupported topology net format");
  SEAMNET_CHECK(options_json.isString(), path << ": options entry is not a string");
  if (metadata_json) {
    c10::IValue meta;
    *metadata_json = archive.try_read(kMetadataKey, meta) && meta.isString() ? meta.toStringRef() : "{}";
  }
  TopologyNet net(topology_net_options_from_json(options_json.toStringRef()));

  load_module_checked(*net, archive, path);
  return net;
}

}  // namespace seamnet::nn
