#include "seamnet/raster/dataset.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/load.h"
#include "seamnet/pattern/halves.h"
#include "seamnet/pattern/styles.h"

namespace seamnet::raster {
namespace {

constexpr char kMagic[8] = {'S', 'E', 'A', 'M', 'N', 'E', 'T', 'C'};
constexpr size_t kMaxPanels = 10000;

bool little_endian() {
  const uint16_t x = 1;
  uint8_t b;
  std::memcpy(&b, &x, 1);
  return b == 1;
}

// Appends plain values in host (little-endian) order.
class ByteWriter {
 public:
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t n = out_.size();
    out_.resize(n + sizeof(T));
    std::memcpy(&out_[n], &v, sizeof(T));
  }
  template <class T>
  void put_array(const T* p, size_t count) {
    const size_t n = out_.size();
    out_.resize(n + sizeof(T) * count);
    if (count) std::memcpy(&out_[n], p, sizeof(T) * count);
  }
  void put_string(const std::string& s) {
    SEAMNET_CHECK(s.size() < 65536, "string too long for the cache: " << s.size() << " bytes");
    put<uint16_t>(static_cast<uint16_t>(s.size()));
    put_array(s.data(), s.size());
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads plain values, throwing ParseError at the first byte past the end.
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string where) : b_(bytes), where_(std::move(where)) {}
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_array(T* p, size_t count, const char* what) {
    need(sizeof(T) * count, what);
    if (count) std::memcpy(p, b_.data() + pos_, sizeof(T) * count);
    pos_ += sizeof(T) * count;
  }
  std::string get_string(const char* what) {
    uint16_t n = get<uint16_t>(what);
    need(n, what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool done() const { return pos_ == b_.size(); }
  [[noreturn]] void fail(const std::string& what, const std::string& msg) const { throw ParseError(where_, what, msg); }

 private:
  void need(size_t n, const char* what) const {
    if (n > b_.size() - pos_) fail(what, "truncated record (need " + std::to_string(n) + " more bytes)");
  }
  const std::string& b_;
  std::string where_;
  size_t pos_ = 0;
};

std::vector<uint8_t> pack_bits(const float* plane, size_t n) {
  std::vector<uint8_t> out((n + 7) / 8, 0);
  for (size_t i = 0; i < n; ++i)
    if (plane[i] > 0) out[i >> 3] |= static_cast<uint8_t>(1u << (i & 7));
  return out;
}

bool bit(const std::vector<uint8_t>& bits, size_t i) { return (bits[i >> 3] >> (i & 7)) & 1u; }

size_t popcount(const std::vector<uint8_t>& bits, size_t n) {
  size_t c = 0;
  for (size_t i = 0; i < n; ++i) c += bit(bits, i);
  return c;
}

float dequantise(int q, double levels) { return static_cast<float>(static_cast<double>(q) / levels); }

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

// --- Corpus and split -----------------------------------------------------------------------------

std::vector<CorpusEntry> read_corpus(const std::string& dir) {
  const std::string index = (std::filesystem::path(dir) / "index.csv").string();
  std::istringstream in(read_text_file(index));
  std::string line;
  if (!std::getline(in, line)) throw ParseError(index, "", "empty index");
  std::vector<std::string> head = split_csv_line(line);
  if (head.size() < 4 || head[0] != "id" || head[1] != "upper" || head[2] != "bottom" || head[3] != "waistband")
    throw ParseError(index, "line 1", "expected the header id,upper,bottom,waistband[,tags], got '" + line + "'");
  std::vector<CorpusEntry> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> f = split_csv_line(line);
    if (f.size() < 4 || f[0].empty())
      throw ParseError(index, "line " + std::to_string(lineno), "expected at least 4 fields, got '" + line + "'");
    CorpusEntry e;
    e.id = f[0];
    e.type = f[1] + "+" + f[2] + "+" + f[3];
    e.path = (std::filesystem::path(dir) / (e.id + "_specification.json")).string();
    if (std::filesystem::exists(e.path)) out.push_back(std::move(e));
  }
  return out;
}

Split make_split(const std::vector<CorpusEntry>& entries, double val_fraction, uint64_t seed) {
  SEAMNET_CHECK(val_fraction >= 0 && val_fraction <= 1, "validation fraction " << val_fraction << " not in [0, 1]");
  std::map<std::string, std::vector<std::string>> by_type;
  std::set<std::string> seen;
  for (const CorpusEntry& e : entries) {
    SEAMNET_CHECK(seen.insert(e.id).second, "pattern id '" << e.id << "' appears twice in the corpus");
    by_type[e.type].push_back(e.id);
  }
  // Largest remainder: every type gets floor(n·f), the rest of round(N·f) goes to the types with
  // the largest fractional parts (ties: type name order), so the total is as close to f as it gets.
  struct Quota {
    std::string type;
    size_t base;
    double frac;
  };
  std::vector<Quota> q;
  size_t total = 0;
  for (auto& [type, ids] : by_type) {
    double want = ids.size() * val_fraction;
    q.push_back({type, static_cast<size_t>(std::floor(want)), want - std::floor(want)});
    total += ids.size();
  }
  size_t target = static_cast<size_t>(std::llround(total * val_fraction)), have = 0;
  for (const Quota& x : q) have += x.base;
  std::vector<size_t> order(q.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return q[a].frac > q[b].frac; });
  for (size_t k = 0; k < order.size() && have < target; ++k, ++have) q[order[k]].base += 1;

  Split s;
  s.seed = seed;
  s.val_fraction = val_fraction;
  for (const Quota& x : q) {
    std::vector<std::string> ids = by_type[x.type];
    std::sort(ids.begin(), ids.end());
    SplitMix rng(mix_seed(seed, fnv1a(x.type)));
    for (size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[rng.next() % i]);
    for (size_t i = 0; i < ids.size(); ++i) (i < x.base ? s.val : s.train).push_back(ids[i]);
  }
  std::sort(s.train.begin(), s.train.end());
  std::sort(s.val.begin(), s.val.end());
  return s;
}

std::string split_to_json(const Split& s) {
  Json j = Json::object();
  j["seed"] = s.seed;
  j["val_fraction"] = s.val_fraction;
  j["stratified_by"] = "upper+bottom+waistband";
  j["counts"] = {{"train", s.train.size()}, {"val", s.val.size()}};
  j["train"] = s.train;
  j["val"] = s.val;
  // One id per line keeps diffs of the split file readable.
  std::string out = "{\n";
  out += "  \"seed\": " + j["seed"].dump() + ",\n";
  out += "  \"val_fraction\": " + j["val_fraction"].dump() + ",\n";
  out += "  \"stratified_by\": " + j["stratified_by"].dump() + ",\n";
  out += "  \"counts\": " + j["counts"].dump() + ",\n";
  for (const char* key : {"train", "val"}) {
    out += std::string("  \"") + key + "\": [";
    const auto& ids = std::string(key) == "train" ? s.train : s.val;
    for (size_t i = 0; i < ids.size(); ++i) out += (i ? ",\n    " : "\n    ") + Json(ids[i]).dump();
    out += ids.empty() ? "]" : "\n  ]";
    out += std::string(key) == "train" ? ",\n" : "\n";
  }
  out += "}\n";
  return out;
}

Split parse_split(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(source, "", std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw ParseError(source, "", "expected an object");
  Split s;
  for (const char* key : {"train", "val"}) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_array()) throw ParseError(source, key, "expected a list of pattern ids");
    std::vector<std::string>& ids = std::string(key) == "train" ? s.train : s.val;
    for (size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_string()) throw ParseError(source, std::string(key) + "[" + std::to_string(i) + "]", "expected a string");
      ids.push_back((*it)[i].get<std::string>());
    }
  }
  if (j.contains("seed") && j["seed"].is_number_unsigned()) s.seed = j["seed"].get<uint64_t>();
  if (j.contains("val_fraction") && j["val_fraction"].is_number()) s.val_fraction = j["val_fraction"].get<double>();
  std::set<std::string> train(s.train.begin(), s.train.end());
  for (const std::string& id : s.val)
    if (train.count(id)) throw ParseError(source, "val", "pattern '" + id + "' is in both train and val");
  return s;
}

Split read_split(const std::string& path) { return parse_split(read_text_file(path), path); }

// --- Records --------------------------------------------------------------------------------------

std::vector<int> interchangeable_panels(const CachedGarment& g) {
  return group_panels(g.panel_count(), [&](int i, int j) {
    const CachedPanel& a = g.panels[i];
    const CachedPanel& b = g.panels[j];
    return same_descriptors(a.descriptors.data(), b.descriptors.data(), kNumDescriptors) &&
           a.mask_bits == b.mask_bits && a.boundary_bits == b.boundary_bits && a.uniform_bits == b.uniform_bits &&
           a.tangent == b.tangent && a.distance == b.distance;
  });
}

CachedGarment encode_garment(const GarmentInput& in, const std::string& id, const std::string& type) {
  SEAMNET_CHECK(!in.panels.empty(), "garment '" << id << "' has no panels");
  CachedGarment g;
  g.id = id;
  g.type = type;
  g.res_px = in.panels[0].raster.res_px;
  g.samples = static_cast<int>(in.panels[0].raster.samples.size());
  g.uniform_scale_px_per_cm = static_cast<float>(in.uniform_scale_px_per_cm);
  const size_t plane = static_cast<size_t>(g.res_px) * g.res_px;
  const int n = in.panel_count();
  for (int i = 0; i < n; ++i) {
    const PanelRaster& r = in.panels[i].raster;
    SEAMNET_CHECK(r.res_px == g.res_px && static_cast<int>(r.samples.size()) == g.samples,
                  "panels of one garment rasterised differently");
    CachedPanel p;
    const PanelDescriptors& d = r.descriptors;
    p.descriptors = {static_cast<float>(d.perimeter_cm), static_cast<float>(d.area_cm2), static_cast<float>(d.width_cm),
                     static_cast<float>(d.height_cm), static_cast<float>(d.scale_px_per_cm)};
    p.label = static_cast<int8_t>(i < static_cast<int>(in.targets.labels.size()) ? in.targets.labels[i] : -1);
    for (const BoundarySample& s : r.samples) {
      p.sample_xy.push_back(s.x_px);
      p.sample_xy.push_back(s.y_px);
    }
    p.mask_bits = pack_bits(r.channel(kMask), plane);
    p.boundary_bits = pack_bits(r.channel(kBoundary), plane);
    p.uniform_bits = pack_bits(r.channel(kUniformMask), plane);
    for (size_t q = 0; q < plane; ++q) {
      if (r.channel(kBoundary)[q] > 0) {
        p.tangent.push_back(static_cast<int8_t>(std::lround(static_cast<double>(r.channel(kTangentX)[q]) * 127.0)));
        p.tangent.push_back(static_cast<int8_t>(std::lround(static_cast<double>(r.channel(kTangentY)[q]) * 127.0)));
      }
      if (r.channel(kMask)[q] > 0)
        p.distance.push_back(static_cast<uint8_t>(std::lround(static_cast<double>(r.channel(kDistance)[q]) * 255.0)));
    }
    g.panels.push_back(std::move(p));
  }
  g.pairs = in.pairs;
  g.connectivity = in.targets.connectivity;
  if (g.connectivity.empty()) g.connectivity.assign(static_cast<size_t>(n) * n, 0);
  for (const SeamTarget& t : in.targets.seams) {
    const PanelInput& pi = in.panels.at(t.panel);
    CachedSeam s;
    s.panel = static_cast<uint16_t>(t.panel);
    s.partner = static_cast<uint16_t>(t.partner);
    for (const BoundaryInterval& iv : t.intervals)
      s.intervals.push_back({static_cast<float>(iv.start_cm), static_cast<float>(iv.length_cm)});
    std::vector<uint8_t> sm = sample_mask(pi.raster, t.intervals, pi.boundary.length());
    std::vector<float> smf(sm.begin(), sm.end());
    s.sample_bits = pack_bits(smf.data(), smf.size());
    std::vector<uint8_t> img = seam_image(in, t);
    std::vector<float> on;
    for (size_t q = 0; q < plane; ++q)
      if (pi.raster.channel(kBoundary)[q] > 0) on.push_back(img[q]);
    s.pixel_bits = pack_bits(on.data(), on.size());
    g.seams.push_back(std::move(s));
  }
  return g;
}

std::string serialise_garment(const CachedGarment& g) {
  ByteWriter w;
  w.put_string(g.id);
  w.put_string(g.type);
  const uint32_t n = static_cast<uint32_t>(g.panels.size());
  w.put<uint32_t>(n);
  w.put<float>(g.uniform_scale_px_per_cm);
  for (const CachedPanel& p : g.panels) {
    w.put_array(p.descriptors.data(), p.descriptors.size());
    w.put<int8_t>(p.label);
    w.put_array(p.sample_xy.data(), p.sample_xy.size());
    w.put_array(p.mask_bits.data(), p.mask_bits.size());
    w.put_array(p.boundary_bits.data(), p.boundary_bits.size());
    w.put_array(p.uniform_bits.data(), p.uniform_bits.size());
    w.put<uint32_t>(static_cast<uint32_t>(p.tangent.size() / 2));
    w.put_array(p.tangent.data(), p.tangent.size());
    w.put<uint32_t>(static_cast<uint32_t>(p.distance.size()));
    w.put_array(p.distance.data(), p.distance.size());
  }
  for (const features::PairFeature& f : g.pairs) {
    w.put<float>(f.similarity);
    w.put<float>(f.cos_theta);
    w.put<float>(f.sin_theta);
    w.put<float>(f.consistency);
    w.put<int16_t>(f.segment_a);
    w.put<int16_t>(f.segment_b);
  }
  w.put_array(g.connectivity.data(), g.connectivity.size());
  w.put<uint32_t>(static_cast<uint32_t>(g.seams.size()));
  for (const CachedSeam& s : g.seams) {
    w.put<uint16_t>(s.panel);
    w.put<uint16_t>(s.partner);
    w.put<uint16_t>(static_cast<uint16_t>(s.intervals.size()));
    for (const auto& iv : s.intervals) w.put_array(iv.data(), 2);
    w.put_array(s.sample_bits.data(), s.sample_bits.size());
    w.put<uint32_t>(static_cast<uint32_t>(s.pixel_bits.size()));
    w.put_array(s.pixel_bits.data(), s.pixel_bits.size());
  }
  return w.take();
}

CachedGarment deserialise_garment(const std::string& bytes, int res, int samples, const std::string& where) {
  ByteReader r(bytes, where);
  CachedGarment g;
  g.res_px = res;
  g.samples = samples;
  const size_t plane = static_cast<size_t>(res) * res, plane_bytes = (plane + 7) / 8;
  g.id = r.get_string("id");
  g.type = r.get_string("type");
  const uint32_t n = r.get<uint32_t>("panel count");
  if (n == 0 || n > kMaxPanels) r.fail("panel count", "implausible panel count " + std::to_string(n));
  g.uniform_scale_px_per_cm = r.get<float>("uniform scale");
  g.panels.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    const std::string at = "panels[" + std::to_string(i) + "]";
    CachedPanel& p = g.panels[i];
    r.get_array(p.descriptors.data(), p.descriptors.size(), "descriptors");
    p.label = r.get<int8_t>("label");
    p.sample_xy.resize(2 * static_cast<size_t>(samples));
    r.get_array(p.sample_xy.data(), p.sample_xy.size(), "samples");
    for (auto* bits : {&p.mask_bits, &p.boundary_bits, &p.uniform_bits}) {
      bits->resize(plane_bytes);
      r.get_array(bits->data(), plane_bytes, "bit plane");
    }
    const uint32_t nt = r.get<uint32_t>("tangent count");
    if (nt != popcount(p.boundary_bits, plane)) r.fail(at + ".tangent", "count does not match the boundary pixels");
    p.tangent.resize(2 * static_cast<size_t>(nt));
    r.get_array(p.tangent.data(), p.tangent.size(), "tangent");
    const uint32_t nd = r.get<uint32_t>("distance count");
    if (nd != popcount(p.mask_bits, plane)) r.fail(at + ".distance", "count does not match the mask pixels");
    p.distance.resize(nd);
    r.get_array(p.distance.data(), p.distance.size(), "distance");
  }
  g.pairs.resize(static_cast<size_t>(n) * n);
  for (features::PairFeature& f : g.pairs) {
    f.similarity = r.get<float>("pairs");
    f.cos_theta = r.get<float>("pairs");
    f.sin_theta = r.get<float>("pairs");
    f.consistency = r.get<float>("pairs");
    f.segment_a = r.get<int16_t>("pairs");
    f.segment_b = r.get<int16_t>("pairs");
  }
  g.connectivity.resize(static_cast<size_t>(n) * n);
  r.get_array(g.connectivity.data(), g.connectivity.size(), "connectivity");
  const uint32_t ns = r.get<uint32_t>("seam count");
  if (ns > static_cast<size_t>(n) * n) r.fail("seams", "implausible seam count " + std::to_string(ns));
  g.seams.resize(ns);
  for (uint32_t k = 0; k < ns; ++k) {
    CachedSeam& s = g.seams[k];
    s.panel = r.get<uint16_t>("seam panel");
    s.partner = r.get<uint16_t>("seam partner");
    if (s.panel >= n || s.partner >= n) r.fail("seams[" + std::to_string(k) + "]", "panel index out of range");
    const uint16_t ni = r.get<uint16_t>("interval count");
    s.intervals.resize(ni);
    for (auto& iv : s.intervals) r.get_array(iv.data(), 2, "intervals");
    s.sample_bits.resize((static_cast<size_t>(samples) + 7) / 8);
    r.get_array(s.sample_bits.data(), s.sample_bits.size(), "sample bits");
    const uint32_t nb = r.get<uint32_t>("pixel bit count");
    if (nb != (g.panels[s.panel].tangent.size() / 2 + 7) / 8)
      r.fail("seams[" + std::to_string(k) + "]", "pixel bits do not match the panel's boundary");
    s.pixel_bits.resize(nb);
    r.get_array(s.pixel_bits.data(), nb, "pixel bits");
  }
  if (!r.done()) r.fail("", "trailing bytes after the record");
  return g;
}

void CachedGarment::decode_channels(int i, float* out) const {
  const CachedPanel& p = panels.at(i);
  const size_t plane = static_cast<size_t>(res_px) * res_px;
  std::fill(out, out + kNumChannels * plane, 0.0f);
  size_t kt = 0, kd = 0;
  for (size_t q = 0; q < plane; ++q) {
    if (bit(p.mask_bits, q)) {
      out[kMask * plane + q] = 1.0f;
      out[kDistance * plane + q] = dequantise(p.distance[kd++], 255.0);
    }
    if (bit(p.boundary_bits, q)) {
      out[kBoundary * plane + q] = 1.0f;
      out[kTangentX * plane + q] = dequantise(p.tangent[2 * kt], 127.0);
      out[kTangentY * plane + q] = dequantise(p.tangent[2 * kt + 1], 127.0);
      ++kt;
    }
    if (bit(p.uniform_bits, q)) out[kUniformMask * plane + q] = 1.0f;
  }
}

std::vector<float> CachedGarment::decode_channels(int i) const {
  std::vector<float> out(static_cast<size_t>(kNumChannels) * res_px * res_px);
  decode_channels(i, out.data());
  return out;
}

std::vector<float> CachedGarment::decode_seam_image(int k) const {
  const CachedSeam& s = seams.at(k);
  const CachedPanel& p = panels.at(s.panel);
  const size_t plane = static_cast<size_t>(res_px) * res_px;
  std::vector<float> out(plane, 0.0f);
  size_t kb = 0;
  for (size_t q = 0; q < plane; ++q)
    if (bit(p.boundary_bits, q)) {
      if (bit(s.pixel_bits, kb)) out[q] = 1.0f;
      ++kb;
    }
  return out;
}

std::vector<float> CachedGarment::decode_seam_samples(int k) const {
  const CachedSeam& s = seams.at(k);
  std::vector<float> out(samples);
  for (int i = 0; i < samples; ++i) out[i] = bit(s.sample_bits, i) ? 1.0f : 0.0f;
  return out;
}

std::array<float, kNumDescriptors> CachedGarment::network_descriptors(int i, double fill) const {
  const auto& d = panels.at(i).descriptors;
  PanelDescriptors pd{d[0], d[1], d[2], d[3], d[4]};
  RasterOptions o;
  o.res_px = res_px;
  o.fill = fill;
  return normalised_descriptors(pd, o);
}

std::array<float, features::kNumPairFeatures> CachedGarment::edge_features(int i, int j) const {
  const features::PairFeature& f = pairs.at(static_cast<size_t>(i) * panels.size() + j);
  return {f.cos_theta, f.sin_theta, f.consistency, f.similarity};
}

// --- Files ----------------------------------------------------------------------------------------

CacheWriter::CacheWriter(const std::string& path, const CacheHeader& header)
    : path_(path), tmp_(path + ".partial"), header_(header) {
  SEAMNET_CHECK(little_endian(), "the cache format is little-endian; this machine is not");
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error("cannot write '" + tmp_ + "'");
  // Placeholder header; finish() rewrites it with the count and index offset.
  ByteWriter w;
  w.put_array(kMagic, 8);
  w.put<uint32_t>(kCacheVersion);
  w.put<uint32_t>(header_.res_px);
  w.put<uint32_t>(header_.samples);
  w.put<uint32_t>(header_.channels);
  w.put<uint64_t>(0);
  w.put<uint64_t>(0);
  w.put<uint32_t>(static_cast<uint32_t>(header_.options_json.size()));
  w.put_array(header_.options_json.data(), header_.options_json.size());
  std::string h = w.take();
  out_.write(h.data(), static_cast<std::streamsize>(h.size()));
  offset_ = h.size();
}

CacheWriter::~CacheWriter() {
  if (!finished_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void CacheWriter::append(const std::string& record) {
  SEAMNET_CHECK(!finished_, "cache '" << path_ << "' already finished");
  out_.write(record.data(), static_cast<std::streamsize>(record.size()));
  if (!out_) throw Error("write to '" + tmp_ + "' failed");
  index_.emplace_back(offset_, record.size());
  offset_ += record.size();
}

void CacheWriter::finish() {
  SEAMNET_CHECK(!finished_, "cache '" << path_ << "' already finished");
  ByteWriter w;
  for (const auto& [off, size] : index_) {
    w.put<uint64_t>(off);
    w.put<uint64_t>(size);
  }
  std::string idx = w.take();
  out_.write(idx.data(), static_cast<std::streamsize>(idx.size()));
  // Count and index offset sit right after magic, version, R, S and channels.
  out_.seekp(8 + 4 * 4);
  uint64_t count = index_.size(), index_offset = offset_;
  out_.write(reinterpret_cast<const char*>(&count), 8);
  out_.write(reinterpret_cast<const char*>(&index_offset), 8);
  out_.close();
  if (!out_) throw Error("write to '" + tmp_ + "' failed");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw Error("cannot rename '" + tmp_ + "' to '" + path_ + "': " + ec.message());
  finished_ = true;
}

CacheReader::CacheReader(const std::string& path) : path_(path) {
  in_.open(path, std::ios::binary);
  if (!in_) throw Error("cannot read '" + path + "'");
  in_.seekg(0, std::ios::end);
  const uint64_t file_size = static_cast<uint64_t>(in_.tellg());
  in_.seekg(0);
  std::string fixed(8 + 4 * 4 + 8 + 8 + 4, '\0');
  in_.read(fixed.data(), static_cast<std::streamsize>(fixed.size()));
  if (!in_) throw ParseError(path, "header", "file too short for a seamnet cache");
  ByteReader r(fixed, path);
  char magic[8];
  r.get_array(magic, 8, "header");
  if (std::memcmp(magic, kMagic, 8) != 0) throw ParseError(path, "header", "not a seamnet cache (bad magic)");
  header_.version = r.get<uint32_t>("header");
  if (header_.version != kCacheVersion)
    throw ParseError(path, "header", "cache version " + std::to_string(header_.version) + ", this build reads " +
                                         std::to_string(kCacheVersion));
  header_.res_px = r.get<uint32_t>("header");
  header_.samples = r.get<uint32_t>("header");
  header_.channels = r.get<uint32_t>("header");
  header_.garment_count = r.get<uint64_t>("header");
  const uint64_t index_offset = r.get<uint64_t>("header");
  const uint32_t json_len = r.get<uint32_t>("header");
  if (header_.res_px < 8 || header_.res_px > 4096 || header_.samples == 0 || header_.samples > (1u << 20) ||
      header_.channels != kNumChannels)
    throw ParseError(path, "header", "implausible resolution, sample or channel count");
  if (json_len > file_size || index_offset > file_size || header_.garment_count > (file_size - index_offset) / 16)
    throw ParseError(path, "header", "truncated cache (index past the end of the file)");
  header_.options_json.assign(json_len, '\0');
  in_.read(header_.options_json.data(), json_len);
  if (!in_) throw ParseError(path, "header", "truncated options");
  std::string idx(header_.garment_count * 16, '\0');
  in_.seekg(static_cast<std::streamoff>(index_offset));
  in_.read(idx.data(), static_cast<std::streamsize>(idx.size()));
  if (!in_) throw ParseError(path, "index", "truncated index");
  ByteReader ir(idx, path);
  for (uint64_t i = 0; i < header_.garment_count; ++i) {
    uint64_t off = ir.get<uint64_t>("index"), size = ir.get<uint64_t>("index");
    if (off > index_offset || size > index_offset - off)
      throw ParseError(path, "index[" + std::to_string(i) + "]", "record outside the file");
    index_.emplace_back(off, size);
  }
}

CachedGarment CacheReader::read(size_t i) {
  SEAMNET_CHECK(i < index_.size(), "garment " << i << " out of range (cache holds " << index_.size() << ")");
  std::string bytes(index_[i].second, '\0');
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(index_[i].first));
  in_.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in_) throw ParseError(path_, "record " + std::to_string(i), "truncated record");
  return deserialise_garment(bytes, static_cast<int>(header_.res_px), static_cast<int>(header_.samples),
                             path_ + ": record " + std::to_string(i));
}

bool CacheReader::next(CachedGarment* out) {
  if (cursor_ >= index_.size()) return false;
  *out = read(cursor_++);
  return true;
}

// --- Building ------------------------------------------------------------------------------------

std::string options_to_json(const GarmentInputOptions& o) {
  Json j = Json::object();
  j["raster"] = {{"res_px", o.raster.res_px}, {"fill", o.raster.fill}, {"samples", o.raster.samples},
                 {"flatten_tol_px", o.raster.flatten_tol_px}};
  j["canon"] = {{"corner_deg", o.canon.corner_deg}, {"merge_tol_cm", o.canon.merge_tol_cm},
                {"control_grid_cm", o.canon.control_grid_cm}, {"resample_spacing_cm", o.canon.resample_spacing_cm}};
  j["similarity"] = {{"tau_l_cm", o.similarity.tau_l_cm}, {"w_length", o.similarity.w_length},
                     {"w_straightness", o.similarity.w_straightness}, {"w_turning", o.similarity.w_turning}};
  j["augment"] = {{"rotate", o.augment.rotate}, {"max_rotation_deg", o.augment.max_rotation_deg},
                  {"mirror", o.augment.mirror}, {"scale", o.augment.scale},
                  {"max_scale_change", o.augment.max_scale_change}, {"jitter", o.augment.jitter},
                  {"jitter_cm", o.augment.jitter_cm}, {"mirror_each", o.augment.mirror_each},
                  {"seed", o.augment.seed}};
  j["quantisation"] = {{"tangent", "int8, value*127"}, {"distance", "uint8, value*255"}};
  return j.dump();
}

DatasetBuildSummary build_dataset(const std::vector<CorpusEntry>& entries, const Split* split,
                                  const std::string& out_dir, const DatasetBuildOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  SEAMNET_CHECK(options.threads >= 1, "thread count must be at least 1");
  SEAMNET_CHECK(options.cut_probability >= 0 && options.cut_probability <= 1, "cut probability must lie in [0, 1]");
  SEAMNET_CHECK(options.godet_probability >= 0 && options.godet_probability <= 1, "godet probability must lie in [0, 1]");
  SEAMNET_CHECK(options.tier_probability >= 0 && options.tier_probability <= 1, "tier probability must lie in [0, 1]");
  SEAMNET_CHECK(options.godet_skirt_probability >= 0 && options.godet_skirt_probability <= 1,
                "godet skirt probability must lie in [0, 1]");
  SEAMNET_CHECK(options.levels_probability >= 0 && options.levels_probability <= 1, "levels probability must lie in [0, 1]");
  SEAMNET_CHECK(options.augment_copies >= 0, "augmented copy count must be ≥ 0");
  SEAMNET_CHECK(options.augment_copies == 0 || options.input.augment.any(),
                "augmented copies requested but no augmentation is switched on");
  std::filesystem::create_directories(out_dir);
  DatasetBuildSummary sum;

  constexpr int kJoined = -1, kCut = -2, kGodets = -3, kTiers = -4, kGodetSkirt = -5, kLevels = -6;
  struct Job {
    const CorpusEntry* entry;
    int file;
    int copy;  // 0: the garment itself; k ≥ 1: augmented copy k; kJoined, kCut, kGodets, kTiers, kGodetSkirt, kLevels: styled copies
  };
  std::vector<std::string> names;
  std::vector<Job> jobs;
  auto add_training = [&](const CorpusEntry& e) {  // the garment, then its copies
    for (int k = 0; k <= options.augment_copies; ++k) jobs.push_back({&e, 0, k});
    if (options.joined_copies) jobs.push_back({&e, 0, kJoined});
    if (options.cut_probability > 0) jobs.push_back({&e, 0, kCut});
    if (options.godet_probability > 0) jobs.push_back({&e, 0, kGodets});
    if (options.tier_probability > 0) jobs.push_back({&e, 0, kTiers});
    if (options.godet_skirt_probability > 0) jobs.push_back({&e, 0, kGodetSkirt});
    if (options.levels_probability > 0) jobs.push_back({&e, 0, kLevels});
  };
  if (split) {
    names = {"train", "val"};
    std::set<std::string> train(split->train.begin(), split->train.end()), val(split->val.begin(), split->val.end());
    for (const CorpusEntry& e : entries) {
      if (train.count(e.id)) {
        add_training(e);
      } else if (val.count(e.id)) {
        jobs.push_back({&e, 1, 0});
      } else {
        ++sum.skipped;
      }
    }
  } else {
    names = {"all"};
    for (const CorpusEntry& e : entries) add_training(e);
  }

  CacheHeader header;
  header.res_px = static_cast<uint32_t>(options.input.raster.res_px);
  header.samples = static_cast<uint32_t>(options.input.raster.samples);
  header.options_json = options_to_json(options.input);
  std::vector<std::unique_ptr<CacheWriter>> writers;
  std::vector<std::string> paths;
  for (const std::string& n : names) {
    paths.push_back((std::filesystem::path(out_dir) / (n + ".snc")).string());
    writers.push_back(std::make_unique<CacheWriter>(paths.back(), header));
  }

  struct Result {
    std::string bytes, error;
    size_t panels = 0, pairs = 0, seam_pairs = 0;
    bool joined = false, cut = false;
    int style = 0;  // the styled copy's kind (kGodets …), 0: none
  };
  auto run = [&](const Job& job, Result& res) {
    try {
      Pattern p = load_pattern(job.entry->path);
      GarmentInputOptions o = options.input;
      std::string id = job.entry->id;
      std::vector<Seam> seams;  // ground truth given as seams (cut copies) instead of stitches
      bool given = false;
      const uint64_t garment_seed = mix_seed(options.input.augment.seed, fnv1a(job.entry->id));
      if (job.copy > 0) {
        o.augment.seed = mix_seed(garment_seed, job.copy);
        id += "#aug" + std::to_string(job.copy);
      } else {
        o.augment = AugmentOptions{};
      }
      if (job.copy == kJoined) {
        JoinOptions jo;
        jo.probability = options.join_probability;
        jo.seed = garment_seed;
        JoinedPattern joined = join_halves(p, jo);
        if (joined.joined_count == 0) return;  // nothing to join: no copy
        p = std::move(joined.pattern);
        id += "#joined";
        res.joined = true;
      } else if (job.copy == kCut) {
        CutOptions co;
        co.probability = options.cut_probability;
        co.seed = mix_seed(garment_seed, 2);
        CutPattern cut = cut_panels(p, seams_from_stitches(p, make_boundaries(p), o.seams), co);
        if (cut.cut_count == 0) return;  // nothing cut: no copy
        p = std::move(cut.pattern);
        seams = std::move(cut.seams);
        given = true;
        id += "#cut";
        res.cut = true;
      } else if (job.copy <= kGodets && job.copy >= kLevels) {
        // Each kind its own coin and style seed (godets and tiers as in session 23), so a garment's
        // copy of one kind is the same whichever other kinds are switched on.
        struct Kind {
          int copy;
          Style style;
          double probability;
          const char* suffix;
          uint64_t coin, seed;
        };
        const Kind kinds[] = {{kGodets, Style::kGodets, options.godet_probability, "#godets", 3, 5},
                              {kTiers, Style::kTiers, options.tier_probability, "#tiers", 4, 6},
                              {kGodetSkirt, Style::kGodetSkirt, options.godet_skirt_probability, "#godetskirt", 7, 9},
                              {kLevels, Style::kLevels, options.levels_probability, "#levels", 8, 10}};
        const Kind& k = *std::find_if(std::begin(kinds), std::end(kinds), [&](const Kind& x) { return x.copy == job.copy; });
        std::mt19937_64 coin(mix_seed(garment_seed, k.coin));
        if (std::uniform_real_distribution<double>(0.0, 1.0)(coin) >= k.probability) return;
        StyledPattern styled = add_style(p, k.style, mix_seed(garment_seed, k.seed));
        if (styled.added == 0) return;  // no skirt to change: no copy
        p = std::move(styled.pattern);
        id += k.suffix;
        res.style = job.copy;
      }
      const GarmentInput g = given ? build_garment_input(p, seams, o) : build_garment_input(p, o);
      CachedGarment c = encode_garment(g, id, job.entry->type);
      res.bytes = serialise_garment(c);
      res.panels = c.panels.size();
      res.pairs = c.panels.size() * (c.panels.size() - 1) / 2;
      res.seam_pairs = c.seams.size();
    } catch (const std::exception& e) {
      res.error = job.entry->id + ": " + e.what();
    }
  };

  const size_t total = jobs.size();
  const size_t chunk = std::max<size_t>(16, 8 * static_cast<size_t>(options.threads));
  size_t done = 0;
  if (options.progress) options.progress(0, total);
  for (size_t begin = 0; begin < total; begin += chunk) {
    const size_t end = std::min(total, begin + chunk);
    std::vector<Result> results(end - begin);
    std::atomic<size_t> next{begin};
    auto worker = [&]() {
      for (size_t i = next++; i < end; i = next++) run(jobs[i], results[i - begin]);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < options.threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    for (size_t i = begin; i < end; ++i) {
      Result& r = results[i - begin];
      if (!r.error.empty()) {
        sum.failures.push_back(r.error);
        continue;
      }
      if (r.bytes.empty()) continue;  // a joined or cut copy with nothing to join or cut
      if (r.joined) ++sum.joined;
      if (r.cut) ++sum.cut;
      if (r.style == kGodets) ++sum.godets;
      if (r.style == kTiers) ++sum.tiers;
      if (r.style == kGodetSkirt) ++sum.godet_skirts;
      if (r.style == kLevels) ++sum.levels;
      writers[jobs[i].file]->append(r.bytes);
      ++sum.patterns;
      sum.panels += r.panels;
      sum.pairs += r.pairs;
      sum.seam_pairs += r.seam_pairs;
    }
    done = end;
    if (options.progress) options.progress(done, total);
  }
  for (size_t f = 0; f < writers.size(); ++f) {
    sum.files.emplace_back(paths[f], writers[f]->count());
    writers[f]->finish();
  }
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace seamnet::raster
