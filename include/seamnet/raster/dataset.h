#pragma once
/// The dataset pipeline: corpus index → train/val split → a compact binary cache of network inputs
/// and targets, one file per split, and a reader that streams garments back (seamnet_nn turns them
/// into tensors).
///
/// Cache file (`.snc`, little-endian; docs/ARCHITECTURE-raster.md has the byte table):
///
///   header   "SEAMNETC" · u32 version (1) · u32 R · u32 S · u32 channels (6) · u64 garment count ·
///            u64 index offset · u32 n · n bytes of JSON (the options the cache was built with)
///   records  one per garment, in corpus order (independent of the thread count)
///   index    garment count × (u64 offset, u64 size)
///
/// A record holds the id and garment type, and per panel: the 5 raw descriptors (f32), the GT
/// label (i8), the S boundary samples' image coordinates (f32 × 2), the mask, boundary and uniform
/// mask as bit planes (R²/8 bytes each), the tangent field as i8 pairs (value·127) on the boundary
/// pixels in row-major order, and the distance field as u8 (value·255) on the mask pixels in
/// row-major order. The rasteriser quantises to exactly these steps, so decoding gives back the
/// images bit for bit. Then the N·N pair features (4 × f32 + 2 × i16), the N·N GT connectivity (u8)
/// and the GT seams: per ordered pair (A, B) with a seam, the canonical intervals (f32 × 2), the
/// S-sample mask (bits) and the seam indicator image as one bit per boundary pixel of A.
/// At R = 128 a panel takes about 12 KB.

#include <array>
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "seamnet/raster/garment_input.h"

namespace seamnet::raster {

// --- Corpus and split -----------------------------------------------------------------------------

/// One pattern of a corpus folder.
struct CorpusEntry {
  std::string id;    ///< e.g. rand_00YONAPXZE
  std::string type;  ///< "upper+bottom+waistband", e.g. "FittedShirt+SkirtCircle+StraightWB"
  std::string path;  ///< <dir>/<id>_specification.json
};

/// Reads `<dir>/index.csv` (header id,upper,bottom,waistband[,tags]). Rows whose specification file
/// is missing are skipped. Throws ParseError on a malformed index.
std::vector<CorpusEntry> read_corpus(const std::string& dir);

struct Split {
  uint64_t seed = 1;
  double val_fraction = 0.1;
  std::vector<std::string> train, val;  ///< pattern ids, sorted
};

/// Stratified by garment type: within each type the ids are shuffled (seeded) and round(n·f) go to
/// validation. Deterministic: the same entries (in any order), fraction and seed give the same split.
Split make_split(const std::vector<CorpusEntry>& entries, double val_fraction, uint64_t seed);
std::string split_to_json(const Split& split);
Split parse_split(const std::string& json_text, const std::string& source);
Split read_split(const std::string& path);

// --- Cache records --------------------------------------------------------------------------------

struct CachedPanel {
  std::array<float, kNumDescriptors> descriptors{};  ///< raw: perimeter, area, width, height, scale
  int8_t label = -1;
  std::vector<float> sample_xy;   ///< #S × 2, image coordinates of the boundary samples
  std::vector<uint8_t> mask_bits, boundary_bits, uniform_bits;  ///< R²/8 each, row-major, LSB first
  std::vector<int8_t> tangent;    ///< #boundary pixels × 2
  std::vector<uint8_t> distance;  ///< #mask pixels
};

struct CachedSeam {
  uint16_t panel = 0, partner = 0;
  std::vector<std::array<float, 2>> intervals;  ///< canonical (start, length) on `panel`, cm
  std::vector<uint8_t> sample_bits;             ///< #S bits
  std::vector<uint8_t> pixel_bits;              ///< one bit per boundary pixel of `panel`, row-major
};

/// One garment as the cache stores it, with decoders to float images.
struct CachedGarment {
  std::string id, type;
  int res_px = 0, samples = 0;
  float uniform_scale_px_per_cm = 0;
  std::vector<CachedPanel> panels;
  std::vector<features::PairFeature> pairs;  ///< #N·N
  std::vector<uint8_t> connectivity;         ///< #N·N
  std::vector<CachedSeam> seams;

  int panel_count() const { return static_cast<int>(panels.size()); }
  /// All channels of panel i: [kNumChannels, R, R] floats into `out`.
  void decode_channels(int panel, float* out) const;
  std::vector<float> decode_channels(int panel) const;
  /// Seam indicator image of seams[k]: [R, R] of 0/1.
  std::vector<float> decode_seam_image(int k) const;
  /// S-sample mask of seams[k]: #S of 0/1.
  std::vector<float> decode_seam_samples(int k) const;
  /// Network descriptors (normalised_descriptors) of panel i; `fill` as the cache was built.
  std::array<float, kNumDescriptors> network_descriptors(int panel, double fill = 0.85) const;
  /// The pair's network edge features {cos θ, sin θ, consistency, similarity}.
  std::array<float, features::kNumPairFeatures> edge_features(int i, int j) const;
};

/// interchangeable_panels (garment_input.h) on cached panels: equal descriptors and identical
/// stored images (mask, boundary, uniform mask, tangents, distances).
std::vector<int> interchangeable_panels(const CachedGarment& g);

/// Packs a GarmentInput (with targets) into cache form.
CachedGarment encode_garment(const GarmentInput& input, const std::string& id, const std::string& type);
/// Record bytes and back. `where` names the record in error messages.
std::string serialise_garment(const CachedGarment& g);
CachedGarment deserialise_garment(const std::string& bytes, int res_px, int samples, const std::string& where);

struct CacheHeader {
  uint32_t version = 1;
  uint32_t res_px = 0;
  uint32_t samples = 0;
  uint32_t channels = kNumChannels;
  uint64_t garment_count = 0;
  std::string options_json = "{}";
};
constexpr uint32_t kCacheVersion = 1;

/// Writes a cache to a temporary file beside `path`; `finish()` adds the index and header and
/// renames it into place. Destroyed unfinished, it removes the temporary: no half-written cache.
class CacheWriter {
 public:
  CacheWriter(const std::string& path, const CacheHeader& header);
  ~CacheWriter();
  CacheWriter(const CacheWriter&) = delete;
  CacheWriter& operator=(const CacheWriter&) = delete;
  void append(const std::string& record);
  void finish();
  uint64_t count() const { return index_.size(); }

 private:
  std::string path_, tmp_;
  CacheHeader header_;
  std::ofstream out_;
  std::vector<std::pair<uint64_t, uint64_t>> index_;
  uint64_t offset_ = 0;
  bool finished_ = false;
};

/// Streams garments from a cache, sequentially (`next`) or by index (`read`). Throws ParseError
/// naming the file on a bad magic, an unknown version, or truncated data.
class CacheReader {
 public:
  explicit CacheReader(const std::string& path);
  const CacheHeader& header() const { return header_; }
  size_t size() const { return index_.size(); }
  CachedGarment read(size_t i);
  /// The next garment in file order; false at the end.
  bool next(CachedGarment* out);
  void rewind() { cursor_ = 0; }

 private:
  std::string path_;
  std::ifstream in_;
  CacheHeader header_;
  std::vector<std::pair<uint64_t, uint64_t>> index_;
  size_t cursor_ = 0;
};

// --- Building ------------------------------------------------------------------------------------

struct DatasetBuildOptions {
  GarmentInputOptions input;
  int threads = 1;
  /// Extra augmented copies of every training garment (ids "<id>#aug<k>"); needs input.augment flags.
  int augment_copies = 0;
  /// Also a copy of every training garment with its halves joined into whole pieces (join_halves,
  /// pattern/halves.h; id "<id>#joined"), where any pair qualifies; garments with none add nothing.
  bool joined_copies = false;
  /// join_halves' probability per eligible seam (its seed comes from the garment id).
  double join_probability = 1.0;
  /// Also a copy of every training garment with torso, skirt and trouser panels cut apart along a
  /// new seam (cut_panels, pattern/halves.h; id "<id>#cut"), each with this probability; 0: none.
  double cut_probability = 0;
  /// Also a copy of every training garment with skirt panels, with this probability, whose skirts
  /// have godet inserts (add_godets, pattern/styles.h; id "<id>#godets"); 0: none.
  double godet_probability = 0;
  /// The same with tiers under the skirts (add_tiers; id "<id>#tiers"); 0: none.
  double tier_probability = 0;
  /// The same as GarmentCode's GodetSkirt (add_godet_skirt; id "<id>#godetskirt"; only garments
  /// whose skirts all have straight level hems and no slit); 0: none.
  double godet_skirt_probability = 0;
  /// The same as GarmentCode's SkirtLevels (add_tiers with skirt_levels_options; id "<id>#levels"); 0: none.
  double levels_probability = 0;
  /// Called from the calling thread as garments finish: (done, total).
  std::function<void(size_t, size_t)> progress;
};

struct DatasetBuildSummary {
  size_t patterns = 0;     ///< garments written (augmented copies included)
  size_t joined = 0;       ///< of which joined copies (DatasetBuildOptions::joined_copies)
  size_t cut = 0;          ///< of which cut copies (DatasetBuildOptions::cut_probability)
  size_t godets = 0;       ///< of which copies with godets (DatasetBuildOptions::godet_probability)
  size_t tiers = 0;        ///< of which copies with tiers (DatasetBuildOptions::tier_probability)
  size_t godet_skirts = 0; ///< of which GodetSkirt copies (DatasetBuildOptions::godet_skirt_probability)
  size_t levels = 0;       ///< of which SkirtLevels copies (DatasetBuildOptions::levels_probability)
  size_t panels = 0;
  size_t pairs = 0;        ///< unordered panel pairs, N(N−1)/2 per garment
  size_t seam_pairs = 0;   ///< ordered pairs with a GT seam
  size_t skipped = 0;      ///< not in the split
  std::vector<std::string> failures;  ///< "id: message", patterns that could not be read or rasterised
  std::vector<std::pair<std::string, size_t>> files;  ///< (path, garments)
  double seconds = 0;
};

/// Builds `<out_dir>/train.snc` and `val.snc` (with a split) or `<out_dir>/all.snc` (without).
/// Output bytes do not depend on `threads`.
DatasetBuildSummary build_dataset(const std::vector<CorpusEntry>& entries, const Split* split,
                                  const std::string& out_dir, const DatasetBuildOptions& options);

/// The JSON written into the cache header for these options.
std::string options_to_json(const GarmentInputOptions& options);

}  // namespace seamnet::raster
