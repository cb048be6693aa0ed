// The dataset pipeline: lossless cache records, the file format's failure modes, thread-count
// independence, the stratified split.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/garmentcode.h"
#include "seamnet/raster/dataset.h"
#include "../test_patterns.h"

namespace seamnet::raster {
namespace {

const std::string kData = SEAMNET_TEST_DATA;
const std::string kFixture = kData + "/raster/skirt_dart.json";
const std::string kCorpus = kData + "/raster/corpus";

std::string temp_dir(const std::string& name) {
  std::string d = ::testing::TempDir() + "seamnet_dataset_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string read_bytes(const std::string& path) { return read_text_file(path); }

void write_bytes(const std::string& path, const std::string& s) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

TEST(DatasetCache, EncodeDecodeIsLossless) {
  GarmentInput g = build_garment_input(read_garmentcode(kFixture));
  CachedGarment c = encode_garment(g, "fixture", "null+PencilSkirt+StraightWB");
  std::string bytes = serialise_garment(c);
  CachedGarment d = deserialise_garment(bytes, c.res_px, c.samples, "test");
  EXPECT_EQ(serialise_garment(d), bytes);
  ASSERT_EQ(d.panel_count(), g.panel_count());
  for (int i = 0; i < g.panel_count(); ++i) {
    std::vector<float> ch = d.decode_channels(i);
    const std::vector<float>& want = g.panels[i].raster.channels;
    ASSERT_EQ(ch.size(), want.size());
    EXPECT_EQ(std::memcmp(ch.data(), want.data(), ch.size() * sizeof(float)), 0) << "panel " << i;
    for (size_t k = 0; k < g.panels[i].raster.samples.size(); ++k) {
      EXPECT_EQ(d.panels[i].sample_xy[2 * k], g.panels[i].raster.samples[k].x_px);
      EXPECT_EQ(d.panels[i].sample_xy[2 * k + 1], g.panels[i].raster.samples[k].y_px);
    }
    EXPECT_EQ(d.panels[i].label, g.targets.labels[i]);
    auto nd = d.network_descriptors(i);
    auto want_nd = normalised_descriptors(g.panels[i].raster.descriptors, RasterOptions{});
    for (int k = 0; k < kNumDescriptors; ++k) EXPECT_NEAR(nd[k], want_nd[k], 1e-6);
  }
  ASSERT_EQ(d.seams.size(), g.targets.seams.size());
  for (size_t k = 0; k < d.seams.size(); ++k) {
    std::vector<uint8_t> img = seam_image(g, g.targets.seams[k]);
    std::vector<float> back = d.decode_seam_image(static_cast<int>(k));
    for (size_t q = 0; q < img.size(); ++q) ASSERT_EQ(back[q], static_cast<float>(img[q]));
    const PanelInput& p = g.panels[g.targets.seams[k].panel];
    std::vector<uint8_t> sm = sample_mask(p.raster, g.targets.seams[k].intervals, p.boundary.length());
    std::vector<float> sb = d.decode_seam_samples(static_cast<int>(k));
    for (size_t q = 0; q < sm.size(); ++q) ASSERT_EQ(sb[q], static_cast<float>(sm[q]));
  }
  auto e = d.edge_features(0, 1);
  EXPECT_EQ(e[0], g.pair(0, 1).cos_theta);
  EXPECT_EQ(e[2], g.pair(0, 1).consistency);
}

TEST(DatasetCache, WriterReaderRoundTrip) {
  const std::string dir = temp_dir("roundtrip");
  const std::string path = dir + "/x.snc";
  GarmentInput g = build_garment_input(read_garmentcode(kFixture));
  std::string r0 = serialise_garment(encode_garment(g, "a", "t1"));
  std::string r1 = serialise_garment(encode_garment(g, "b", "t2"));
  CacheHeader h;
  h.res_px = 128;
  h.samples = 256;
  h.options_json = "{\"x\":1}";
  {
    CacheWriter w(path, h);
    w.append(r0);
    w.append(r1);
    EXPECT_FALSE(std::filesystem::exists(path));  // nothing in place before finish()
    w.finish();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  CacheReader rd(path);
  EXPECT_EQ(rd.size(), 2u);
  EXPECT_EQ(rd.header().res_px, 128u);
  EXPECT_EQ(rd.header().options_json, "{\"x\":1}");
  CachedGarment c;
  ASSERT_TRUE(rd.next(&c));
  EXPECT_EQ(c.id, "a");
  EXPECT_EQ(serialise_garment(c), r0);
  ASSERT_TRUE(rd.next(&c));
  EXPECT_EQ(c.type, "t2");
  EXPECT_FALSE(rd.next(&c));
  EXPECT_EQ(rd.read(0).id, "a");
  EXPECT_THROW(rd.read(2), Error);
}

TEST(DatasetCache, UnfinishedWriterLeavesNothing) {
  const std::string dir = temp_dir("unfinished");
  {
    CacheWriter w(dir + "/x.snc", CacheHeader{1, 64, 16, kNumChannels, 0, "{}"});
    w.append("abc");
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(DatasetCache, BadFilesAreRejected) {
  const std::string dir = temp_dir("bad");
  GarmentInput g = build_garment_input(read_garmentcode(kFixture));
  const std::string good = dir + "/good.snc";
  {
    CacheWriter w(good, CacheHeader{1, 128, 256, kNumChannels, 0, "{}"});
    w.append(serialise_garment(encode_garment(g, "a", "t")));
    w.finish();
  }
  const std::string bytes = read_bytes(good);
  auto expect_parse_error = [&](const std::string& content, const std::string& needle) {
    const std::string p = dir + "/bad.snc";
    write_bytes(p, content);
    try {
      CacheReader r(p);
      r.read(0);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.file().substr(0, p.size()), p);
    }
  };
  std::string magic = bytes;
  magic[0] = 'X';
  expect_parse_error(magic, "bad magic");
  std::string version = bytes;
  version[8] = 9;
  expect_parse_error(version, "version 9");
  expect_parse_error(bytes.substr(0, 20), "too short");
  expect_parse_error(bytes.substr(0, bytes.size() - 8), "truncated");
  // A record cut short inside a valid file: shrink the record size in the index.
  std::string cut = bytes;
  uint64_t size;
  std::memcpy(&size, &cut[cut.size() - 8], 8);
  size -= 10;
  std::memcpy(&cut[cut.size() - 8], &size, 8);
  expect_parse_error(cut, "truncated record");
  EXPECT_THROW(CacheReader(dir + "/missing.snc"), Error);
}

TEST(DatasetCorpus, ReadsIndexAndSkipsMissingFiles) {
  std::vector<CorpusEntry> e = read_corpus(kCorpus);
  ASSERT_EQ(e.size(), 3u);  // tiny_missing has no file
  EXPECT_EQ(e[0].id, "tiny_a");
  EXPECT_EQ(e[0].type, "null+PencilSkirt+StraightWB");
  const std::string dir = temp_dir("badindex");
  write_bytes(dir + "/index.csv", "name,kind\nx,y\n");
  EXPECT_THROW(read_corpus(dir), ParseError);
  EXPECT_THROW(read_corpus(dir + "/nope"), Error);
}

TEST(DatasetBuild, OutputDoesNotDependOnThreadCount) {
  std::vector<CorpusEntry> e = read_corpus(kCorpus);
  DatasetBuildOptions o;
  o.input.raster.res_px = 64;
  o.input.raster.samples = 64;
  std::vector<std::string> outs;
  for (int threads : {1, 3}) {
    o.threads = threads;
    const std::string dir = temp_dir("threads" + std::to_string(threads));
    size_t last = 0;
    o.progress = [&](size_t done, size_t total) {
      EXPECT_LE(done, total);
      EXPECT_GE(done, last);
      last = done;
    };
    DatasetBuildSummary s = build_dataset(e, nullptr, dir, o);
    EXPECT_EQ(s.patterns, 2u);
    ASSERT_EQ(s.failures.size(), 1u);
    EXPECT_EQ(s.failures[0].rfind("tiny_c:", 0), 0u) << s.failures[0];
    EXPECT_EQ(s.panels, 5u);
    EXPECT_EQ(s.pairs, 3u + 1u);
    EXPECT_EQ(last, 3u);
    outs.push_back(read_bytes(dir + "/all.snc"));
  }
  EXPECT_EQ(outs[0], outs[1]);
  o.progress = nullptr;
  // With a split and augmented copies: train gets the copies, val does not.
  Split split;
  split.train = {"tiny_a"};
  split.val = {"tiny_b"};
  o.threads = 2;
  o.augment_copies = 2;
  o.input.augment.rotate = true;
  const std::string dir = temp_dir("split");
  DatasetBuildSummary s = build_dataset(e, &split, dir, o);
  EXPECT_EQ(s.skipped, 1u);  // tiny_c is in neither list
  CacheReader train(dir + "/train.snc"), val(dir + "/val.snc");
  ASSERT_EQ(train.size(), 3u);
  EXPECT_EQ(val.size(), 1u);
  EXPECT_EQ(train.read(0).id, "tiny_a");
  EXPECT_EQ(train.read(2).id, "tiny_a#aug2");
  EXPECT_NE(train.read(1).panels[0].mask_bits, train.read(0).panels[0].mask_bits);
}

TEST(DatasetBuild, JoinedCopiesForTrainingGarmentsWithHalves) {
  // A corpus of two: front halves sewn at the centre and to a band (joinable), and tiny_a (not).
  using testing_patterns::polygon;
  using testing_patterns::rect;
  const std::string corpus = temp_dir("joined_corpus");
  Pattern p;
  p.panels = {polygon("right_ftorso", {{0, 0}, {20, 0}, {20, 30}, {8, 50}, {0, 46}}),
              rect("wb_front", 0, -20, 40, 6),
              polygon("left_ftorso", {{-20, 0}, {0, 0}, {0, 46}, {-8, 50}, {-20, 30}})};
  p.stitches = {{{0, 4}, {2, 1}, false}, {{0, 0}, {1, 2}, false}, {{2, 0}, {1, 0}, false}};
  write_garmentcode(p, corpus + "/halves_specification.json");
  std::filesystem::copy_file(kCorpus + "/tiny_a_specification.json", corpus + "/tiny_a_specification.json");
  write_bytes(corpus + "/index.csv", "id,upper,bottom,waistband\nhalves,Shirt,null,null\ntiny_a,null,PencilSkirt,StraightWB\n");
  Split split;
  split.train = {"halves", "tiny_a"};
  DatasetBuildOptions o;
  o.input.raster.res_px = 32;
  o.input.raster.samples = 64;
  o.joined_copies = true;
  const std::string dir = temp_dir("joined");
  const DatasetBuildSummary s = build_dataset(read_corpus(corpus), &split, dir, o);
  EXPECT_TRUE(s.failures.empty());
  EXPECT_EQ(s.patterns, 3u);
  EXPECT_EQ(s.joined, 1u);
  CacheReader train(dir + "/train.snc");
  ASSERT_EQ(train.size(), 3u);
  EXPECT_EQ(train.read(0).id, "halves");
  EXPECT_EQ(train.read(0).panel_count(), 3);
  const CachedGarment joined = train.read(1);
  EXPECT_EQ(joined.id, "halves#joined");
  ASSERT_EQ(joined.panel_count(), 2);
  EXPECT_EQ(joined.panels[0].label, train.read(0).panels[0].label);
  // Seams per ordered pair: 6 on the halves (each half with the band and with the other half), 2
  // on the joined copy (the whole piece with the band): the centre seam is gone.
  EXPECT_EQ(train.read(0).seams.size(), 6u);
  EXPECT_EQ(joined.seams.size(), 2u);
  EXPECT_EQ(train.read(2).id, "tiny_a");  // nothing to join: no copy
}

TEST(DatasetBuild, CutCopiesCarryTheSeamsOverToThePieces) {
  using testing_patterns::rect;
  const std::string corpus = temp_dir("cut_corpus");
  Pattern p;  // a skirt front 50 × 60 whose waist is sewn to a band
  p.panels = {rect("skirt_front", 0, 0, 50, 60), rect("wb_front", 0, 70, 50, 5)};
  p.stitches = {{{0, 2}, {1, 0}, false}};
  write_garmentcode(p, corpus + "/skirt_specification.json");
  write_bytes(corpus + "/index.csv", "id,upper,bottom,waistband\nskirt,null,PencilSkirt,StraightWB\n");
  Split split;
  split.train = {"skirt"};
  DatasetBuildOptions o;
  o.input.raster.res_px = 32;
  o.input.raster.samples = 64;
  o.cut_probability = 1;
  const std::string dir = temp_dir("cut");
  const DatasetBuildSummary s = build_dataset(read_corpus(corpus), &split, dir, o);
  EXPECT_TRUE(s.failures.empty());
  EXPECT_EQ(s.cut, 1u);
  CacheReader train(dir + "/train.snc");
  ASSERT_EQ(train.size(), 2u);
  const CachedGarment cut = train.read(1);
  EXPECT_EQ(cut.id, "skirt#cut");
  ASSERT_EQ(cut.panel_count(), 3);
  // Ordered pairs with a seam: each piece with the band and back (4), the pieces with each other (2).
  EXPECT_EQ(cut.seams.size(), 6u);
  EXPECT_EQ(cut.connectivity[0 * 3 + 1], 1);
  EXPECT_EQ(cut.connectivity[0 * 3 + 2], 1);
  EXPECT_EQ(cut.connectivity[1 * 3 + 2], 1);
  EXPECT_EQ(cut.panels[0].label, train.read(0).panels[0].label);
}

TEST(DatasetSplit, StratifiedDeterministicAndRoundTrips) {
  std::vector<CorpusEntry> e;
  auto add = [&](const std::string& type, int n) {
    for (int i = 0; i < n; ++i) e.push_back({type + "_" + std::to_string(i), type, ""});
  };
  add("A", 50);
  add("B", 30);
  add("C", 3);
  Split s = make_split(e, 0.1, 1);
  EXPECT_EQ(s.val.size(), 8u);  // round(83 · 0.1); 5 from A, 3 from B, none from C
  EXPECT_EQ(s.train.size() + s.val.size(), e.size());
  int va = 0, vb = 0;
  for (const std::string& id : s.val) {
    va += id[0] == 'A';
    vb += id[0] == 'B';
  }
  EXPECT_EQ(va, 5);
  EXPECT_EQ(vb, 3);
  std::vector<CorpusEntry> shuffled(e.rbegin(), e.rend());
  Split t = make_split(shuffled, 0.1, 1);
  EXPECT_EQ(s.train, t.train);
  EXPECT_EQ(s.val, t.val);
  Split u = make_split(e, 0.1, 2);
  EXPECT_NE(s.val, u.val);
  Split back = parse_split(split_to_json(s), "mem");
  EXPECT_EQ(back.train, s.train);
  EXPECT_EQ(back.val, s.val);
  EXPECT_EQ(back.seed, 1u);
  EXPECT_THROW(parse_split("{\"train\": [\"x\"], \"val\": [\"x\"]}", "mem"), ParseError);
  EXPECT_THROW(parse_split("[1]", "mem"), ParseError);
  e.push_back(e[0]);
  EXPECT_THROW(make_split(e, 0.1, 1), Error);
}

TEST(DatasetSplit, CommittedSplitCoversTheCorpus) {
  const std::string split = std::string(SEAMNET_TEST_DATA) + "/../../splits/split.json";
  if (!std::filesystem::exists(split)) GTEST_SKIP() << "no " << split;
  Split s = read_split(split);
  EXPECT_GT(s.train.size(), 8 * s.val.size());
  EXPECT_LT(s.train.size(), 10 * s.val.size());
}

}  // namespace
}  // namespace seamnet::raster
