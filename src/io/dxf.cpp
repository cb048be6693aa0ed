// DXF-AAMA / ASTM D6673 reader.
//
// The file is read in three passes, each of which can fail with a message that names the place:
//  1. tokenize: the text becomes (group code, value, line) pairs. A code line that is not an
//     integer means binary data or garbage; an odd number of lines means the file was cut short.
//  2. structure: SECTION/ENDSEC, BLOCK/ENDBLK and POLYLINE/VERTEX/SEQEND are matched into blocks
//     of entities. A section or block left open is a truncated file.
//  3. pieces: each block is interpreted by layer (see dxf.h), the blocks of the chosen size are
//     picked, the boundary stretches are chained into one loop, half pieces are unfolded about
//     their mirror line, and quantities become mirrored copies.
// Numbers are parsed only where they are used, strictly (the whole value, finite, within ±1e8),
// so a flipped byte in a coordinate is reported with its line rather than read as a wrong shape.

#include "seamnet/io/dxf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string_view>
#include <vector>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/io/garmentcode.h"

namespace seamnet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxCoord = 1e8;  // file units; anything larger is taken for corruption
constexpr int kMaxQuantity = 64;

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
  return std::string(s.substr(a, b - a));
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool iequals(const std::string& a, const std::string& b) { return upper(trim(a)) == upper(trim(b)); }

/// A short printable rendering of untrusted text for messages.
std::string preview(std::string_view s) {
  std::string out;
  for (char ch : s.substr(0, 24)) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (s.size() > 24) out += "...";
  return out;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt(const Vec2& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }

// ------------------------------------------------------------------------------------------------
// Pass 1: group-code / value pairs.

struct Group {
  int code = 0;
  std::string_view value;
  int line = 0;  // line of the group code (1-based)
};

bool parse_group_code(std::string_view s, int& code) {
  size_t i = 0, n = s.size();
  while (i < n && (s[i] == ' ' || s[i] == '\t')) ++i;
  bool neg = false;
  if (i < n && s[i] == '-') {
    neg = true;
    ++i;
  }
  size_t digits = 0;
  long v = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9') {
    if (++digits > 5) return false;
    v = v * 10 + (s[i] - '0');
    ++i;
  }
  while (i < n && (s[i] == ' ' || s[i] == '\t')) ++i;
  if (digits == 0 || i != n) return false;
  if (neg) v = -v;
  if (v < -5 || v > 1071) return false;
  code = static_cast<int>(v);
  return true;
}

std::vector<Group> tokenize(const std::string& text, const std::string& source) {
  if (text.empty()) throw ParseError(source, "", "empty file");
  if (text.compare(0, 18, "AutoCAD Binary DXF") == 0)
    throw ParseError(source, "", "binary DXF is not supported; export the pattern as ASCII DXF");
  std::vector<Group> out;
  size_t pos = 0;
  int line = 0;
  auto next_line = [&](std::string_view& sv) {
    if (pos >= text.size()) return false;
    size_t start = pos;
    while (pos < text.size() && text[pos] != '\n' && text[pos] != '\r') ++pos;
    sv = std::string_view(text).substr(start, pos - start);
    if (pos < text.size()) pos += (text[pos] == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n') ? 2 : 1;
    ++line;
    return true;
  };
  std::string_view code_sv, value_sv;
  while (next_line(code_sv)) {
    const int code_line = line;
    if (trim(code_sv).empty() && pos >= text.size()) break;  // a blank last line
    int code = 0;
    if (!parse_group_code(code_sv, code)) {
      bool binary = std::any_of(code_sv.begin(), code_sv.end(), [](char c) {
        unsigned char u = static_cast<unsigned char>(c);
        return (u < 0x20 && u != '\t') || u == 0x7f;
      });
      throw ParseError(source, "line " + std::to_string(code_line),
                       binary ? "binary data where a group code was expected (not an ASCII DXF file?)"
                              : "expected a group code (an integer), got '" + preview(code_sv) + "'");
    }
    if (!next_line(value_sv))
      throw ParseError(source, "line " + std::to_string(code_line),
                       "group code " + std::to_string(code) + " has no value: the file is truncated");
    for (char c : value_sv) {
      unsigned char u = static_cast<unsigned char>(c);
      if ((u < 0x20 && u != '\t') || u == 0x7f)
        throw ParseError(source, "line " + std::to_string(line), "binary data in a value (not an ASCII DXF file?)");
    }
    out.push_back({code, value_sv, code_line});
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// Pass 2: sections, blocks, entities.

struct Entity {
  std::string type;
  std::string layer;
  int line = 0;
  size_t begin = 0, end = 0;     // its own groups [begin, end) in the group list
  std::vector<Entity> vertices;  // POLYLINE only
};

struct BlockDef {
  std::string name;
  int line = 0;
  size_t begin = 0, end = 0;  // the BLOCK entity's groups (name, base point)
  std::vector<Entity> entities;
};

struct Document {
  std::vector<BlockDef> blocks;
  std::vector<Entity> entities;  // the ENTITIES section
  int insunits = 0;              // $INSUNITS, 0 when absent
};

class StructureParser {
 public:
  StructureParser(const std::vector<Group>& groups, const std::string& source) : g_(groups), src_(source) {}

  Document parse() {
    Document doc;
    bool any_section = false;
    while (pos_ < g_.size()) {
      if (at0("EOF")) break;
      if (g_[pos_].code == 999) {  // comment
        ++pos_;
        continue;
      }
      if (!at0("SECTION"))
        fail(g_[pos_].line, "expected '0 SECTION', got '" + std::to_string(g_[pos_].code) + " " +
                                preview(g_[pos_].value) + "'" + (any_section ? "" : " (not a DXF file?)"));
      any_section = true;
      const int sec_line = g_[pos_].line;
      ++pos_;
      if (pos_ >= g_.size()) fail(sec_line, "SECTION without a name: the file is truncated");
      if (g_[pos_].code != 2) fail(sec_line, "SECTION without a name (group 2)");
      const std::string name = upper(trim(g_[pos_].value));
      ++pos_;
      if (name == "HEADER") {
        parse_header(doc, sec_line);
      } else if (name == "BLOCKS") {
        parse_blocks(doc, sec_line);
      } else if (name == "ENTITIES") {
        read_entity_list(doc.entities, "ENDSEC", "section ENTITIES (line " + std::to_string(sec_line) + ")");
      } else {
        while (!at0("ENDSEC")) {
          if (pos_ >= g_.size()) truncated("section " + name + " (line " + std::to_string(sec_line) + ")", "ENDSEC");
          ++pos_;
        }
        ++pos_;
      }
    }
    if (!any_section) throw ParseError(src_, "", "no SECTION found: not a DXF file");
    return doc;
  }

 private:
  bool at0(const char* name) const { return pos_ < g_.size() && g_[pos_].code == 0 && g_[pos_].value == name; }

  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw ParseError(src_, "line " + std::to_string(line), msg);
  }
  [[noreturn]] void truncated(const std::string& what, const char* marker) const {
    throw ParseError(src_, what, std::string("no ") + marker + " before the end of the file: the file is truncated");
  }

  void parse_header(Document& doc, int sec_line) {
    while (!at0("ENDSEC")) {
      if (pos_ >= g_.size()) truncated("section HEADER (line " + std::to_string(sec_line) + ")", "ENDSEC");
      if (g_[pos_].code == 9 && trim(g_[pos_].value) == "$INSUNITS" && pos_ + 1 < g_.size() && g_[pos_ + 1].code == 70) {
        char* endp = nullptr;
        std::string v = trim(g_[pos_ + 1].value);
        long u = std::strtol(v.c_str(), &endp, 10);
        if (endp && *endp == 0 && u >= 0 && u <= 100) doc.insunits = static_cast<int>(u);
      }
      ++pos_;
    }
    ++pos_;
  }

  void parse_blocks(Document& doc, int sec_line) {
    const std::string where = "section BLOCKS (line " + std::to_string(sec_line) + ")";
    for (;;) {
      if (pos_ >= g_.size()) truncated(where, "ENDSEC");
      if (at0("ENDSEC")) {
        ++pos_;
        return;
      }
      if (at0("EOF")) truncated(where, "ENDSEC");
      if (!at0("BLOCK")) {
        if (g_[pos_].code != 0) fail(g_[pos_].line, "unexpected group code " + std::to_string(g_[pos_].code));
        read_entity();  // a stray entity between blocks: ignored
        continue;
      }
      BlockDef b;
      Entity head = read_entity();
      b.line = head.line;
      b.begin = head.begin;
      b.end = head.end;
      for (size_t i = head.begin; i < head.end; ++i)
        if (g_[i].code == 2) {
          b.name = trim(g_[i].value);
          break;
        }
      read_entity_list(b.entities, "ENDBLK", "block '" + b.name + "' (line " + std::to_string(b.line) + ")");
      doc.blocks.push_back(std::move(b));
    }
  }

  /// Reads entities up to `terminator` (consumed). Running into the end of the file, or into the
  /// end marker of an enclosing structure, means the file was cut short.
  void read_entity_list(std::vector<Entity>& out, const char* terminator, const std::string& what) {
    const bool in_block = std::string(terminator) == "ENDBLK";
    for (;;) {
      if (pos_ >= g_.size() || at0("EOF")) truncated(what, terminator);
      if (at0(terminator)) {
        read_entity();
        return;
      }
      if (in_block && (at0("ENDSEC") || at0("BLOCK"))) truncated(what, terminator);
      if (!in_block && at0("SECTION")) truncated(what, terminator);
      if (g_[pos_].code != 0) fail(g_[pos_].line, "unexpected group code " + std::to_string(g_[pos_].code));
      out.push_back(read_entity());
    }
  }

  /// At a `0 TYPE` group: reads the entity's groups (and a POLYLINE's vertices and SEQEND).
  Entity read_entity() {
    Entity e;
    e.type = upper(trim(g_[pos_].value));
    e.line = g_[pos_].line;
    ++pos_;
    e.begin = pos_;
    while (pos_ < g_.size() && g_[pos_].code != 0) {
      if (g_[pos_].code == 8) e.layer = trim(g_[pos_].value);
      ++pos_;
    }
    e.end = pos_;
    if (e.type == "POLYLINE") {
      while (at0("VERTEX")) e.vertices.push_back(read_entity());
      if (at0("SEQEND")) read_entity();
    }
    return e;
  }

  const std::vector<Group>& g_;
  const std::string& src_;
  size_t pos_ = 0;
};

// ------------------------------------------------------------------------------------------------
// Pass 3: pieces.

/// An outline or a part of one: points with the bulge of the segment that starts at each point
/// (DXF's tan(sweep/4); 0 = straight). bulge.size() == pts.size(); the last one is used when closed.
struct Path {
  std::vector<Vec2> pts;
  std::vector<double> bulge;
  bool closed = false;
  int line = 0;
};

/// p ↦ A·p + t, the placement an INSERT gives a block.
struct Placement {
  double a = 1, b = 0, c = 0, d = 1;  // x' = a x + c y + tx, y' = b x + d y + ty
  Vec2 t = Vec2::Zero();
  Vec2 base = Vec2::Zero();  // the block's base point, subtracted first
  Vec2 apply(const Vec2& p) const {
    Vec2 q = p - base;
    return Vec2(a * q.x() + c * q.y() + t.x(), b * q.x() + d * q.y() + t.y());
  }
  double det() const { return a * d - b * c; }
};

struct NotchLine {
  Vec2 p0, p1;
};

/// Everything one block holds, by meaning, in file units after its INSERT placement.
struct Piece {
  std::string block;
  int line = 0;
  std::map<std::string, std::string> text;  // "PIECE NAME" → value (first one; layer 1 first)
  std::vector<Path> boundary, sew, internal;
  std::vector<std::pair<Vec2, Vec2>> mirror, grain;
  std::vector<Vec2> notches, drills, turns;
  std::vector<NotchLine> notch_lines;
  bool astm_layers = false;  // layer 84/85 seen

  std::string size() const {
    auto it = text.find("SIZE");
    return it == text.end() ? std::string() : trim(it->second);
  }
};

class PieceReader {
 public:
  PieceReader(const std::vector<Group>& groups, const std::string& source) : g_(groups), src_(source) {}

  std::string where(const std::string& block, int line) const {
    return (block.empty() ? std::string() : "block '" + block + "', ") + "line " + std::to_string(line);
  }

  double number(const Group& gr, const std::string& block) const {
    std::string v = trim(gr.value);
    char* endp = nullptr;
    double x = v.empty() ? 0.0 : std::strtod(v.c_str(), &endp);
    if (v.empty() || endp == nullptr || *endp != 0)
      throw ParseError(src_, where(block, gr.line),
                       "group code " + std::to_string(gr.code) + ": '" + preview(v) + "' is not a number");
    if (!std::isfinite(x) || std::abs(x) > kMaxCoord)
      throw ParseError(src_, where(block, gr.line),
                       "group code " + std::to_string(gr.code) + ": value '" + preview(v) +
                           "' is not finite or beyond ±1e8 (corrupt file?)");
    return x;
  }

  /// The first group `code` of an entity, as a number; `fallback` when absent.
  double field(const Entity& e, int code, double fallback, const std::string& block) const {
    for (size_t i = e.begin; i < e.end; ++i)
      if (g_[i].code == code) return number(g_[i], block);
    return fallback;
  }
  bool has(const Entity& e, int code) const {
    for (size_t i = e.begin; i < e.end; ++i)
      if (g_[i].code == code) return true;
    return false;
  }
  std::string text_field(const Entity& e, int code) const {
    for (size_t i = e.begin; i < e.end; ++i)
      if (g_[i].code == code) return trim(g_[i].value);
    return "";
  }
  Vec2 point(const Entity& e, int xcode, const std::string& block, bool required = true) const {
    if (required && (!has(e, xcode) || !has(e, xcode + 10)))
      throw ParseError(src_, where(block, e.line), e.type + " without coordinates (group codes " +
                                                      std::to_string(xcode) + "/" + std::to_string(xcode + 10) + ")");
    return Vec2(field(e, xcode, 0, block), field(e, xcode + 10, 0, block));
  }
  int flags(const Entity& e, const std::string& block) const {
    double f = field(e, 70, 0, block);
    if (f < 0 || f > 65535 || f != std::floor(f))
      throw ParseError(src_, where(block, e.line), e.type + ": bad flags (group code 70)");
    return static_cast<int>(f);
  }
  double bulge(double b, const Entity& e, const std::string& block) const {
    if (std::abs(b) > 1e6) throw ParseError(src_, where(block, e.line), e.type + ": bulge " + fmt(b) + " out of range");
    return b;
  }

  /// Geometry of a line-like entity as a path; returns false for entities that are not lines.
  bool path_of(const Entity& e, const std::string& block, Path& out) const {
    out = Path();
    out.line = e.line;
    if (e.type == "POLYLINE") {
      out.closed = (flags(e, block) & 1) != 0;
      for (const Entity& v : e.vertices) {
        if (v.type != "VERTEX") continue;
        if (flags(v, block) & 16) continue;  // spline frame control point: not on the curve
        out.pts.push_back(point(v, 10, block));
        out.bulge.push_back(bulge(field(v, 42, 0, block), v, block));
      }
      return true;
    }
    if (e.type == "LWPOLYLINE") {
      out.closed = (flags(e, block) & 1) != 0;
      bool have_y = true;
      for (size_t i = e.begin; i < e.end; ++i) {
        const Group& gr = g_[i];
        if (gr.code == 10) {
          if (!have_y) throw ParseError(src_, where(block, gr.line), "LWPOLYLINE vertex without a y (group code 20)");
          out.pts.emplace_back(number(gr, block), 0.0);
          out.bulge.push_back(0.0);
          have_y = false;
        } else if (gr.code == 20 && !out.pts.empty()) {
          out.pts.back().y() = number(gr, block);
          have_y = true;
        } else if (gr.code == 42 && !out.bulge.empty()) {
          out.bulge.back() = bulge(number(gr, block), e, block);
        }
      }
      if (!have_y) throw ParseError(src_, where(block, e.line), "LWPOLYLINE vertex without a y (group code 20)");
      return true;
    }
    if (e.type == "LINE") {
      out.pts = {point(e, 10, block), point(e, 11, block)};
      out.bulge = {0.0, 0.0};
      return true;
    }
    if (e.type == "ARC" || e.type == "CIRCLE") {
      Vec2 c = point(e, 10, block);
      double r = field(e, 40, 0, block);
      if (!(r > 0)) throw ParseError(src_, where(block, e.line), e.type + " with radius " + fmt(r));
      if (e.type == "CIRCLE") {  // two half circles
        out.pts = {c + Vec2(r, 0), c - Vec2(r, 0)};
        out.bulge = {1.0, 1.0};
        out.closed = true;
        return true;
      }
      double a0 = field(e, 50, 0, block) * kPi / 180, a1 = field(e, 51, 360, block) * kPi / 180;
      double sweep = std::fmod(a1 - a0, 2 * kPi);
      if (sweep <= 1e-12) sweep += 2 * kPi;
      if (sweep >= 2 * kPi - 1e-9) {
        out.pts = {c + r * Vec2(std::cos(a0), std::sin(a0)), c - r * Vec2(std::cos(a0), std::sin(a0))};
        out.bulge = {1.0, 1.0};
        out.closed = true;
        return true;
      }
      out.pts = {c + r * Vec2(std::cos(a0), std::sin(a0)), c + r * Vec2(std::cos(a0 + sweep), std::sin(a0 + sweep))};
      out.bulge = {std::tan(sweep / 4), 0.0};
      return true;
    }
    return false;
  }

  static int layer_number(const std::string& layer) {
    if (layer.empty() || layer.size() > 4) return -1;
    int v = 0;
    for (char c : layer) {
      if (c < '0' || c > '9') return -1;
      v = v * 10 + (c - '0');
    }
    return v;
  }

  /// Adds "KEY: value" texts; earlier ones win, so callers pass layer 1 texts first.
  void add_text(std::map<std::string, std::string>& text, const std::string& s) const {
    size_t colon = s.find(':');
    if (colon == std::string::npos || colon == 0) return;
    std::string key = upper(trim(s.substr(0, colon)));
    if (key.empty() || key.size() > 40) return;
    text.emplace(key, trim(s.substr(colon + 1)));
  }

  Piece read(const BlockDef& b, const Placement& place_in) const {
    Piece pc;
    pc.block = b.name;
    pc.line = b.line;
    Placement place = place_in;
    Entity head;
    head.type = "BLOCK";
    head.line = b.line;
    head.begin = b.begin;
    head.end = b.end;
    place.base = Vec2(field(head, 10, 0, b.name), field(head, 20, 0, b.name));
    const double sgn = place.det() < 0 ? -1.0 : 1.0;
    auto tf_path = [&](Path p) {
      for (Vec2& q : p.pts) q = place.apply(q);
      for (double& bu : p.bulge) bu *= sgn;
      return p;
    };
    std::vector<std::string> other_texts;
    for (const Entity& e : b.entities) {
      const int layer = layer_number(e.layer);
      if (layer == 84 || layer == 85) pc.astm_layers = true;
      if (e.type == "TEXT" || e.type == "MTEXT") {
        std::string s = text_field(e, 1);
        if (layer == 1) add_text(pc.text, s);
        else other_texts.push_back(s);
        continue;
      }
      Path path;
      const bool is_path = path_of(e, b.name, path);
      if (is_path) path = tf_path(path);
      const bool is_point = e.type == "POINT";
      Vec2 pt = Vec2::Zero();
      if (is_point) pt = place.apply(point(e, 10, b.name));
      switch (layer) {
        case 1:
          if (is_path) pc.boundary.push_back(path);
          break;
        case 14:
          if (is_path) pc.sew.push_back(path);
          break;
        case 2:
          if (is_point) pc.turns.push_back(pt);
          break;
        case 4:
        case 80:
        case 81:
        case 82:
        case 83:
          if (is_point) pc.notches.push_back(pt);
          else if (is_path && path.pts.size() >= 2) pc.notch_lines.push_back({path.pts.front(), path.pts.back()});
          break;
        case 6:
          if (is_path && path.pts.size() >= 2) pc.mirror.emplace_back(path.pts.front(), path.pts.back());
          break;
        case 7:
          if (is_path && path.pts.size() >= 2) pc.grain.emplace_back(path.pts.front(), path.pts.back());
          break;
        case 8:
        case 11:
          if (is_path && path.pts.size() >= 2) pc.internal.push_back(path);
          break;
        case 13:
          if (is_point) pc.drills.push_back(pt);
          else if (e.type == "CIRCLE") pc.drills.push_back(place.apply(point(e, 10, b.name)));
          break;
        default:
          break;
      }
    }
    for (const std::string& s : other_texts) add_text(pc.text, s);
    return pc;
  }

  Placement placement(const Entity& ins, const std::string& block) const {
    Placement p;
    double sx = field(ins, 41, 1, block), sy = field(ins, 42, 1, block);
    double rot = field(ins, 50, 0, block) * kPi / 180;
    if (sx == 0 || sy == 0) throw ParseError(src_, where("", ins.line), "INSERT of block '" + block + "' with a zero scale");
    double c = std::cos(rot), s = std::sin(rot);
    p.a = c * sx;
    p.b = s * sx;
    p.c = -s * sy;
    p.d = c * sy;
    p.t = Vec2(field(ins, 10, 0, block), field(ins, 20, 0, block));
    return p;
  }


 private:
  const std::vector<Group>& g_;
  const std::string& src_;
};

// ---- outline geometry ------------------------------------------------------------------------

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

double diag_of(const std::vector<Path>& paths) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  bool any = false;
  for (const Path& p : paths)
    for (const Vec2& q : p.pts) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
      any = true;
    }
  return any ? (hi - lo).norm() : 0.0;
}

/// Drops consecutive duplicate points (and the closing duplicate of a closed path).
void dedupe(Path& p, double tol) {
  Path out;
  out.closed = p.closed;
  out.line = p.line;
  for (size_t i = 0; i < p.pts.size(); ++i) {
    if (!out.pts.empty() && (out.pts.back() - p.pts[i]).norm() <= tol) {
      out.bulge.back() = p.bulge[i];  // the zero-length segment goes; the next one keeps its bulge
      continue;
    }
    out.pts.push_back(p.pts[i]);
    out.bulge.push_back(p.bulge[i]);
  }
  if (out.pts.size() >= 2 && (out.pts.front() - out.pts.back()).norm() <= tol) {
    out.pts.pop_back();
    out.bulge.pop_back();
    out.closed = true;
  }
  p = std::move(out);
}

Path reversed(const Path& p) {
  Path r;
  r.closed = p.closed;
  r.line = p.line;
  const size_t n = p.pts.size();
  for (size_t k = 0; k < n; ++k) {
    r.pts.push_back(p.pts[n - 1 - k]);
    r.bulge.push_back(k + 1 < n ? -p.bulge[n - 2 - k] : 0.0);
  }
  return r;
}

/// Appends q to c where q starts (≈) where c ends.
void append(Path& c, const Path& q) {
  c.bulge.back() = q.bulge.front();
  for (size_t k = 1; k < q.pts.size(); ++k) {
    c.pts.push_back(q.pts[k]);
    c.bulge.push_back(q.bulge[k]);
  }
}

/// Links open parts end to end (either direction) while an end lies within `tol` of another.
std::vector<Path> link(std::vector<Path> parts, double tol) {
  std::vector<Path> chains;
  std::vector<bool> used(parts.size(), false);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Path chain = parts[i];
    for (;;) {
      double best = tol;
      int bj = -1, mode = 0;  // 0: back→front, 1: back→back, 2: front←back, 3: front←front
      for (size_t j = 0; j < parts.size(); ++j) {
        if (used[j]) continue;
        const Path& q = parts[j];
        double d[4] = {(chain.pts.back() - q.pts.front()).norm(), (chain.pts.back() - q.pts.back()).norm(),
                       (chain.pts.front() - q.pts.back()).norm(), (chain.pts.front() - q.pts.front()).norm()};
        for (int m = 0; m < 4; ++m)
          if (d[m] <= best) {
            best = d[m];
            bj = static_cast<int>(j);
            mode = m;
          }
        if (best == 0) break;
      }
      if (bj < 0) break;
      used[bj] = true;
      const Path& q = parts[bj];
      switch (mode) {
        case 0: append(chain, q); break;
        case 1: append(chain, reversed(q)); break;
        case 2: {
          Path r = q;
          append(r, chain);
          chain = std::move(r);
          break;
        }
        default: {
          Path r = reversed(q);
          append(r, chain);
          chain = std::move(r);
          break;
        }
      }
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}

/// Chains the stretches of one outline into its closed loop (the largest if there are several).
/// Gaps up to 1 % of the outline's size are closed with a warning; larger ones are errors.
Path chain_outline(std::vector<Path> parts, const std::string& what, const std::string& source,
                   std::vector<std::string>& warnings) {
  const double diag = diag_of(parts);
  const double tol = std::max(1e-6 * diag, 1e-9);
  // The loop starts where the file's first stretch starts, whatever order they are linked in.
  const Vec2 first = !parts.empty() && !parts.front().pts.empty() ? parts.front().pts.front() : Vec2::Zero();
  std::vector<Path> loops, open;
  for (Path& p : parts) {
    dedupe(p, tol);
    if (p.pts.size() < 2) continue;
    (p.closed ? loops : open).push_back(std::move(p));
  }
  auto close_chains = [&](std::vector<Path> chains, double t, bool warn) {
    std::vector<Path> still_open;
    for (Path& c : chains) {
      double gap = (c.pts.front() - c.pts.back()).norm();
      if (c.pts.size() >= 3 && gap <= t) {
        if (warn && gap > tol)
          warnings.push_back(what + ": closed a gap of " + fmt(gap) + " file units in the outline at " + fmt(c.pts.back()));
        if (gap <= tol) {
          c.pts.pop_back();
          c.bulge.pop_back();
        }
        c.closed = true;
        loops.push_back(std::move(c));
      } else {
        still_open.push_back(std::move(c));
      }
    }
    return still_open;
  };
  open = close_chains(link(std::move(open), tol), tol, false);
  if (!open.empty()) open = close_chains(link(std::move(open), 0.01 * diag), 0.01 * diag, true);
  if (loops.empty()) {
    if (open.empty())
      throw ParseError(source, what, "the outline has fewer than 3 points");
    const Path& c = open.front();
    if (c.pts.size() < 3) throw ParseError(source, what, "the outline has fewer than 3 points");
    throw ParseError(source, what, "the outline is not closed: its ends " + fmt(c.pts.front()) + " and " +
                                       fmt(c.pts.back()) + " are " + fmt((c.pts.front() - c.pts.back()).norm()) +
                                       " file units apart");
  }
  if (!open.empty()) warnings.push_back(what + ": " + std::to_string(open.size()) + " open stretch(es) of the outline ignored");
  size_t best = 0;
  for (size_t i = 1; i < loops.size(); ++i)
    if (std::abs(polygon_area(loops[i].pts)) > std::abs(polygon_area(loops[best].pts))) best = i;
  if (loops.size() > 1)
    warnings.push_back(what + ": " + std::to_string(loops.size() - 1) + " further closed outline(s) ignored; the largest is the piece");
  Path loop = std::move(loops[best]);
  dedupe(loop, tol);
  loop.closed = true;
  const bool curved = std::any_of(loop.bulge.begin(), loop.bulge.end(), [](double b) { return b != 0; });
  if (loop.pts.size() < 3 && !(curved && loop.pts.size() == 2))
    throw ParseError(source, what, "the outline has fewer than 3 points");
  size_t start = 0;
  for (size_t i = 1; i < loop.pts.size(); ++i)
    if ((loop.pts[i] - first).norm() < (loop.pts[start] - first).norm()) start = i;
  std::rotate(loop.pts.begin(), loop.pts.begin() + start, loop.pts.end());
  std::rotate(loop.bulge.begin(), loop.bulge.begin() + start, loop.bulge.end());
  return loop;
}

/// Reflection about the line through a with unit direction u.
Vec2 reflect(const Vec2& p, const Vec2& a, const Vec2& u) {
  Vec2 q = p - a;
  return a + 2 * q.dot(u) * u - q;
}

/// Unfolds a half piece about its mirror line (a, b), which must run along the outline.
/// Returns "" on success, else why not.
std::string unfold(Path& loop, const Vec2& a, const Vec2& b, double tol) {
  const size_t n = loop.pts.size();
  if ((b - a).norm() <= tol) return "the mirror line has no length";
  const Vec2 u = (b - a).normalized();
  auto nearest = [&](const Vec2& p) {
    size_t best = 0;
    for (size_t i = 1; i < n; ++i)
      if ((loop.pts[i] - p).norm() < (loop.pts[best] - p).norm()) best = i;
    return best;
  };
  const size_t ia = nearest(a), ib = nearest(b);
  if ((loop.pts[ia] - a).norm() > tol || (loop.pts[ib] - b).norm() > tol || ia == ib)
    return "its ends are not outline vertices";
  auto on_line = [&](size_t from, size_t to) {  // every vertex and segment from → to lies on the line
    for (size_t k = from; k != to; k = (k + 1) % n) {
      if (loop.bulge[k] != 0) return false;
      if (std::abs(cross(u, loop.pts[k] - a)) > tol) return false;
    }
    return true;
  };
  const bool fwd = on_line(ia, ib), bwd = on_line(ib, ia);
  if (fwd == bwd) return fwd ? "the whole outline lies on it" : "it does not run along the outline";
  // The rest of the outline, from one end of the fold round to the other.
  const size_t s = fwd ? ib : ia, t = fwd ? ia : ib;
  std::vector<Vec2> P;
  std::vector<double> B;
  for (size_t k = s;; k = (k + 1) % n) {
    P.push_back(loop.pts[k]);
    if (k == t) break;
    B.push_back(loop.bulge[k]);
  }
  const size_t m = B.size();
  if (m < 2) return "nothing is left to unfold";
  Path out;
  out.closed = true;
  out.line = loop.line;
  for (size_t k = 0; k <= m; ++k) out.pts.push_back(P[k]);
  for (size_t k = 0; k < m; ++k) out.bulge.push_back(B[k]);
  // The mirrored half runs back from the fold's far end; reversing and reflecting both flip a
  // bulge's sign, so each mirrored segment keeps its original's bulge.
  out.bulge.push_back(B[m - 1]);
  for (size_t k = m - 1; k >= 1; --k) {
    out.pts.push_back(reflect(P[k], a, u));
    out.bulge.push_back(B[k - 1]);
  }
  loop = std::move(out);
  return "";
}

/// Distance from p to the nearest segment of any of the paths (bulges ignored).
double distance_to(const Vec2& p, const std::vector<Path>& paths) {
  double best = 1e300;
  for (const Path& path : paths) {
    const size_t n = path.pts.size();
    for (size_t i = 0; i + (path.closed ? 0 : 1) < n; ++i) {
      const Vec2 &a = path.pts[i], &b = path.pts[(i + 1) % n];
      Vec2 d = b - a;
      double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (a + t * d - p).norm());
    }
  }
  return best;
}

/// A closed loop of line/arc edges from points (cm) and bulges.
Panel make_panel(const std::string& name, const std::vector<Vec2>& pts, const std::vector<double>& bulge) {
  Panel p;
  p.name = name;
  p.vertices = pts;
  const int n = static_cast<int>(pts.size());
  for (int k = 0; k < n; ++k) {
    Edge e;
    e.v0 = k;
    e.v1 = (k + 1) % n;
    const Vec2 &p0 = pts[e.v0], &p1 = pts[e.v1];
    const double bu = bulge[k];
    if (std::abs(bu) < 1e-9) {  // straight (a smaller bulge would put the centre out of range)
      e.curve = Curve::line(p0, p1);
    } else {
      const double sweep = 4 * std::atan(bu);
      const Vec2 d = p1 - p0;
      const double chord = d.norm();
      const double r = 0.5 * chord / std::sin(0.5 * std::abs(sweep));
      const Vec2 center = 0.5 * (p0 + p1) + perp(d / chord) * (0.5 * chord / std::tan(0.5 * sweep));
      const double a0 = std::atan2(p0.y() - center.y(), p0.x() - center.x());
      e.curve = Curve::arc(center, r, a0, sweep);
    }
    p.edges.push_back(std::move(e));
  }
  return p;
}

struct Quantity {
  int drawn = 1, mirrored = 0;
};

struct UnitInfo {
  double to_cm = 0;
  double units_in_meter = 0;
  std::string name;
};

bool units_from_name(const std::string& raw, UnitInfo& u) {
  const std::string s = upper(trim(raw));
  if (s == "METRIC" || s == "MM" || s == "MILLIMETER" || s == "MILLIMETERS" || s == "MILLIMETRE" || s == "MILLIMETRES") {
    u = {0.1, 1000, "mm"};
  } else if (s == "CM" || s == "CENTIMETER" || s == "CENTIMETERS" || s == "CENTIMETRE" || s == "CENTIMETRES") {
    u = {1.0, 100, "cm"};
  } else if (s == "ENGLISH" || s == "IN" || s == "INCH" || s == "INCHES") {
    u = {2.54, 100 / 2.54, "in"};
  } else {
    return false;
  }
  return true;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

/// "panel", "panel_2", … so every name is used once.
std::string unique_name(const std::string& base, std::map<std::string, int>& used) {
  std::string name = base.empty() ? std::string("piece") : base;
  if (!used.count(name)) {
    used[name] = 1;
    return name;
  }
  for (int k = used[name] + 1;; ++k) {
    std::string c = name + "_" + std::to_string(k);
    if (!used.count(c)) {
      used[name] = k;
      used[c] = 1;
      return c;
    }
  }
}

}  // namespace

Pattern parse_dxf(const std::string& text, const std::string& source, const DxfReadOptions& options) {
  const std::vector<Group> groups = tokenize(text, source);
  const Document doc = StructureParser(groups, source).parse();
  const PieceReader reader(groups, source);
  Pattern out;
  out.source = source;
  out.garmentcode_loops = false;

  // Style system text (ENTITIES), and where each block is placed.
  std::map<std::string, std::string> style;
  std::map<std::string, int> text_line;
  std::map<std::string, const Entity*> inserts;
  std::map<std::string, int> insert_count;
  for (const Entity& e : doc.entities) {
    if (e.type == "TEXT" || e.type == "MTEXT") {
      std::string s = reader.text_field(e, 1);
      size_t before = style.size();
      reader.add_text(style, s);
      if (style.size() != before) {
        size_t colon = s.find(':');
        text_line[upper(trim(s.substr(0, colon)))] = e.line;
      }
    } else if (e.type == "INSERT") {
      std::string name = reader.text_field(e, 2);
      if (!inserts.count(name)) inserts[name] = &e;
      ++insert_count[name];
    }
  }

  // Read every piece block (numbers anywhere in the file are checked).
  std::vector<Piece> pieces;
  for (const BlockDef& b : doc.blocks) {
    if (!b.name.empty() && (b.name[0] == '*' || b.name[0] == '$')) continue;  // *MODEL_SPACE and friends
    if (b.entities.empty()) continue;
    Placement place;
    if (!inserts.empty()) {
      auto it = inserts.find(b.name);
      if (it == inserts.end()) continue;
      place = reader.placement(*it->second, b.name);
      if (insert_count[b.name] > 1)
        out.warnings.push_back("block '" + b.name + "' is inserted " + std::to_string(insert_count[b.name]) +
                               " times; the first placement is used (Quantity: gives the count)");
    }
    pieces.push_back(reader.read(b, place));
  }
  for (const auto& [name, ins] : inserts)
    if (std::none_of(doc.blocks.begin(), doc.blocks.end(), [&](const BlockDef& b) { return b.name == name; }))
      out.warnings.push_back("line " + std::to_string(ins->line) + ": INSERT of block '" + name + "', which the file does not define");
  if (pieces.empty()) throw ParseError(source, "", "no pattern pieces (no BLOCK with entities) in the file");

  // Units: the option, the style text, any piece's text, then $INSUNITS.
  UnitInfo units;
  if (!options.units.empty()) {
    if (!units_from_name(options.units, units))
      throw ParseError(source, "", "unknown units '" + options.units + "' requested (expected mm, cm or in)");
  } else {
    std::string name;
    std::string where;
    if (style.count("UNITS")) {
      name = style["UNITS"];
      where = "line " + std::to_string(text_line["UNITS"]);
    } else {
      for (const Piece& pc : pieces)
        if (pc.text.count("UNITS")) {
          name = pc.text.at("UNITS");
          where = "block '" + pc.block + "'";
          break;
        }
    }
    if (!where.empty()) {
      if (!units_from_name(name, units))
        throw ParseError(source, where, "unknown units 'Units: " + preview(name) + "' (expected ENGLISH or METRIC)");
    } else if (doc.insunits == 1) {
      units = {2.54, 100 / 2.54, "in"};
    } else if (doc.insunits == 4) {
      units = {0.1, 1000, "mm"};
    } else if (doc.insunits == 5) {
      units = {1.0, 100, "cm"};
    } else {
      throw ParseError(source, "", "no units: the file has no 'Units:' text (ENGLISH or METRIC) and no $INSUNITS");
    }
  }
  out.units_in_meter = units.units_in_meter;

  // Sizes, in file order; pick the one to import.
  std::vector<std::string> sizes;
  for (const Piece& pc : pieces) {
    const std::string s = pc.size();
    if (s.empty()) continue;
    if (std::none_of(sizes.begin(), sizes.end(), [&](const std::string& x) { return iequals(x, s); })) sizes.push_back(s);
  }
  std::string chosen;
  std::string sample = style.count("SAMPLE SIZE") ? style["SAMPLE SIZE"] : "";
  for (const Piece& pc : pieces)
    if (sample.empty() && pc.text.count("SAMPLE SIZE")) sample = pc.text.at("SAMPLE SIZE");
  auto find_size = [&](const std::string& s) -> std::string {
    for (const std::string& x : sizes)
      if (iequals(x, s)) return x;
    return "";
  };
  if (!options.size.empty()) {
    chosen = find_size(options.size);
    if (chosen.empty())
      throw ParseError(source, "", "size '" + options.size + "' is not in the file (sizes: " +
                                       (sizes.empty() ? std::string("none, the file is not graded") : join(sizes)) + ")");
  } else if (!sizes.empty()) {
    chosen = sample.empty() ? "" : find_size(sample);
    if (chosen.empty()) {
      chosen = sizes.front();
      if (sizes.size() > 1)
        out.warnings.push_back(sample.empty() ? "graded file without a 'Sample Size:'; took size '" + chosen + "' (sizes: " + join(sizes) + ")"
                                              : "sample size '" + sample + "' has no pieces; took size '" + chosen + "' (sizes: " + join(sizes) + ")");
    }
  }

  // Quantities per piece name: graded exports write them on the sample size's block only.
  auto piece_name = [&](const Piece& pc) {
    auto it = pc.text.find("PIECE NAME");
    if (it != pc.text.end() && !it->second.empty()) return it->second;
    const std::string s = pc.size();
    if (!s.empty() && pc.block.size() > s.size() + 1 &&
        iequals(pc.block.substr(pc.block.size() - s.size()), s) && pc.block[pc.block.size() - s.size() - 1] == '_')
      return pc.block.substr(0, pc.block.size() - s.size() - 1);
    return pc.block;
  };
  std::map<std::string, std::pair<std::string, const Piece*>> quantity_text;
  for (const Piece& pc : pieces) {
    auto it = pc.text.find("QUANTITY");
    if (it == pc.text.end()) continue;
    auto& slot = quantity_text[piece_name(pc)];
    if (!slot.second || iequals(pc.size(), chosen)) slot = {it->second, &pc};
  }
  auto parse_quantity = [&](const std::string& s, const Piece& pc) {
    Quantity q;
    std::vector<long> v;
    std::string cur;
    for (size_t i = 0; i <= s.size(); ++i) {
      if (i == s.size() || s[i] == ',') {
        std::string t = trim(cur);
        char* endp = nullptr;
        long x = t.empty() ? -1 : std::strtol(t.c_str(), &endp, 10);
        if (t.empty() || *endp != 0 || x < 0 || x > kMaxQuantity)
          throw ParseError(source, "block '" + pc.block + "'", "bad 'Quantity: " + preview(s) + "' (expected a count up to " +
                                                                   std::to_string(kMaxQuantity) + ", or 'n,m' in ASTM files)");
        v.push_back(x);
        cur.clear();
      } else {
        cur += s[i];
      }
    }
    if (v.size() > 2) throw ParseError(source, "block '" + pc.block + "'", "bad 'Quantity: " + preview(s) + "'");
    if (v.size() == 2) {
      q.drawn = static_cast<int>(v[0]);
      q.mirrored = static_cast<int>(v[1]);
    } else {
      q.drawn = static_cast<int>((v[0] + 1) / 2);
      q.mirrored = static_cast<int>(v[0] / 2);
    }
    return q;
  };

  std::map<std::string, int> used_names;
  std::vector<std::string> no_sew, zero_quantity;
  int with_sew = 0;
  bool astm = style.count("ASTM/D13PROPOSAL 1 VERSION") > 0;
  for (const Piece& pc : pieces) {
    const std::string s = pc.size();
    if (!s.empty() && !iequals(s, chosen)) continue;
    astm = astm || pc.astm_layers;
    const std::string what = "block '" + pc.block + "' (line " + std::to_string(pc.line) + ")";
    const bool sew = options.use_sew_line && !pc.sew.empty();
    if (!sew && pc.boundary.empty())
      throw ParseError(source, what, "no boundary: the piece has nothing on layer 1 (cut line) or 14 (sew line)");
    std::vector<std::string> notes;
    Path loop = chain_outline(sew ? pc.sew : pc.boundary, what, source, notes);
    for (std::string& n : notes) out.warnings.push_back(std::move(n));
    if (sew) ++with_sew;
    else no_sew.push_back(pc.block);

    std::vector<Path> all{loop};
    const double diag = diag_of(all);
    const double tol = std::max(1e-4 * diag, 1e-9);
    std::vector<Vec2> notches = pc.notches, drills = pc.drills, turns = pc.turns;
    // A slit notch is a short line from the cut line inwards: its position is the end on the cut line.
    const std::vector<Path>& cut = pc.boundary.empty() ? all : pc.boundary;
    for (const NotchLine& nl : pc.notch_lines)
      notches.push_back(distance_to(nl.p0, cut) <= distance_to(nl.p1, cut) ? nl.p0 : nl.p1);
    std::vector<std::vector<Vec2>> internal;
    for (const Path& p : pc.internal) internal.push_back(p.pts);
    if (options.unfold_mirror_lines) {
      for (const auto& ml : pc.mirror) {
        const Vec2 a = ml.first, u = (ml.second - ml.first).norm() > 0 ? (ml.second - ml.first).normalized() : Vec2(1, 0);
        std::string why = unfold(loop, ml.first, ml.second, tol);
        if (!why.empty()) {
          out.warnings.push_back(what + ": mirror line " + fmt(ml.first) + "–" + fmt(ml.second) +
                                 " not unfolded: " + why);
          continue;
        }
        auto off_line = [&](const Vec2& p) { return std::abs(cross(u, p - a)) > tol; };
        for (std::vector<Vec2>* marks : {&notches, &drills, &turns}) {
          const size_t cnt = marks->size();
          for (size_t i = 0; i < cnt; ++i)
            if (off_line((*marks)[i])) marks->push_back(reflect((*marks)[i], a, u));
        }
        const size_t cnt = internal.size();
        for (size_t i = 0; i < cnt; ++i) {
          if (std::none_of(internal[i].begin(), internal[i].end(), off_line)) continue;
          std::vector<Vec2> r;
          for (const Vec2& p : internal[i]) r.push_back(reflect(p, a, u));
          internal.push_back(std::move(r));
        }
      }
    }

    // File units → cm.
    const double k = units.to_cm;
    std::vector<Vec2> pts;
    for (const Vec2& p : loop.pts) pts.push_back(p * k);
    const std::string base = piece_name(pc);
    Panel panel = make_panel(base, pts, loop.bulge);
    {
      auto [lo, hi] = panel.bbox();
      const double d = (hi - lo).norm();
      if (!(std::abs(panel.signed_area()) > 1e-9 * d * d) || !std::isfinite(panel.signed_area()))
        throw ParseError(source, what, "the outline has zero area (all points on one line)");
    }
    for (const Vec2& p : notches) panel.marks.notches.push_back(p * k);
    for (const Vec2& p : drills) panel.marks.drill_holes.push_back(p * k);
    for (const auto& line : internal) {
      std::vector<Vec2> l;
      for (const Vec2& p : line) l.push_back(p * k);
      panel.marks.internal_lines.push_back(std::move(l));
    }
    if (!pc.grain.empty()) panel.marks.grain_line = {pc.grain.front().first * k, pc.grain.front().second * k};
    if (!turns.empty() && loop.pts.size() * turns.size() < 50'000'000) {
      Json idx = Json::array();
      for (size_t i = 0; i < loop.pts.size(); ++i)
        for (const Vec2& t : turns)
          if ((loop.pts[i] - t).norm() <= tol) {
            idx.push_back(i);
            break;
          }
      panel.extra["dxf_turn_points"] = idx;
    }
    validate_panel(panel);
    const std::string why = find_self_intersection(panel);
    if (!why.empty()) {
      if (options.strict) throw ParseError(source, what, "boundary intersects itself: " + why);
      out.warnings.push_back(what + ": boundary intersects itself: " + why);
    }

    Quantity q;
    auto qt = quantity_text.find(base);
    if (qt != quantity_text.end()) q = parse_quantity(qt->second.first, *qt->second.second);
    if (q.drawn + q.mirrored == 0) {
      zero_quantity.push_back(base);
      q.drawn = 1;
    }
    if (!options.expand_quantity) q = {1, 0};
    auto [lo, hi] = panel.bbox();
    // The mirror axis runs along the grain (through the bounding-box centre), so the copy keeps
    // the grain and the piece's top where they were: x ↦ (lo + hi) − x, or y ↦ … when the grain
    // line lies closer to x than to y.
    bool flip_y = false;
    if (panel.marks.grain_line.size() >= 2) {
      const Vec2 d = panel.marks.grain_line.back() - panel.marks.grain_line.front();
      flip_y = std::abs(d.x()) > std::abs(d.y());
    }
    const double axis2 = flip_y ? lo.y() + hi.y() : lo.x() + hi.x();
    for (int c = 0; c < q.drawn + q.mirrored; ++c) {
      const bool mirrored = c >= q.drawn;
      const int nth = mirrored ? c - q.drawn + 1 : c + 1;
      std::string name = base + (mirrored ? "_mirror" : "") + (nth > 1 ? "_" + std::to_string(nth) : "");
      Panel copy = panel;
      copy.name = unique_name(name, used_names);
      if (mirrored) {
        // y ↦ axis − y is x ↦ −x followed by a half turn.
        if (flip_y)
          copy.transform(kPi, Vec2(0, axis2), /*mirror_x=*/true);
        else
          copy.transform(0.0, Vec2(axis2, 0), /*mirror_x=*/true);
      }
      out.panels.push_back(std::move(copy));
    }
  }
  if (out.panels.empty()) throw ParseError(source, "", "no pattern pieces of size '" + chosen + "' in the file");
  if (!no_sew.empty()) {
    if (with_sew == 0)
      out.warnings.push_back("no sew lines (layer 14): panel boundaries are the cut lines, seam allowance included");
    else
      out.warnings.push_back("no sew line (layer 14) in block(s) " + join(no_sew) +
                             ": their boundaries are the cut lines, seam allowance included");
  }
  if (!zero_quantity.empty())
    out.warnings.push_back("'Quantity: 0' on " + join(zero_quantity) + ": imported once each");

  Json props = Json::object();
  props["source_format"] = astm ? "DXF-ASTM" : "DXF-AAMA";
  if (style.count("STYLE NAME")) props["style_name"] = style["STYLE NAME"];
  if (!chosen.empty()) props["size"] = chosen;
  if (!sample.empty()) props["sample_size"] = sample;
  if (!sizes.empty()) props["sizes"] = sizes;
  props["source_units"] = units.name;
  out.extra["properties"] = props;
  return out;
}

Pattern read_dxf(const std::string& path, const DxfReadOptions& options) {
  const std::string text = read_input_file(path);
  return parse_dxf(text, path, options);
}

}  // namespace seamnet
