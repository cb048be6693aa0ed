// SVG reader: a small XML tokenizer of our own, then the SVG geometry model on top of it.
//
// The XML part accepts what drawing programs write (Inkscape, Illustrator, CLO, browsers):
// elements, attributes in either quote, comments, CDATA, processing instructions, a DOCTYPE with
// an internal subset of simple <!ENTITY> declarations (Illustrator's `&ns_svg;`), the predefined
// and numeric character references. It builds a flat node arena (no recursion while parsing;
// depth capped at 256) and refuses, with a line number, anything that is not well-formed XML.
//
// The geometry part keeps curves exact: every shape is first turned into SVG path segments in
// its user space, then mapped through the accumulated transform (document units → cm and the
// Y flip included) into seamnet curves. Béziers map exactly under any affine map; circular arcs
// only under similarities, so everything else is split into ≤ 90° cubic pieces.

#include "seamnet/io/svg.h"

#include <algorithm>
#include <cctype>
#include <cmath>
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
constexpr double kMaxNumber = 1e9;
constexpr size_t kMaxDepth = 256;
constexpr double kPxCm = 2.54 / 96.0;

std::string trim(std::string_view s) {
  size_t a = 0, b = s.size();
  auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (a < b && ws(s[a])) ++a;
  while (b > a && ws(s[b - 1])) --b;
  return std::string(s.substr(a, b - a));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string preview(std::string_view s) {
  std::string out;
  for (char ch : s.substr(0, 32)) {
    unsigned char c = static_cast<unsigned char>(ch);
    out += (c >= 0x20 && c < 0x7f) ? ch : '?';
  }
  if (s.size() > 32) out += "...";
  return out;
}

bool is_ws(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// ------------------------------------------------------------------------------------------------
// XML

struct XmlNode {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attrs;
  std::vector<int> children;
  int line = 0;

  const std::string* attr(const char* n) const {
    for (const auto& a : attrs)
      if (a.first == n) return &a.second;
    return nullptr;
  }
};

class XmlParser {
 public:
  XmlParser(const std::string& text, const std::string& source) : t_(text), src_(source) {
    for (size_t i = 0; i < t_.size(); ++i)
      if (t_[i] == '\n') newlines_.push_back(i);
  }

  std::vector<XmlNode> parse() {
    if (t_.empty()) throw ParseError(src_, "", "empty file");
    for (size_t i = 0; i < t_.size(); ++i) {
      unsigned char c = static_cast<unsigned char>(t_[i]);
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
        fail(i, "binary data (byte 0x" + hex(c) + "): not an SVG file");
    }
    if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) p_ = 3;
    std::vector<XmlNode> nodes;
    std::vector<int> open;
    bool root_done = false;
    const size_t n = t_.size();
    while (p_ < n) {
      if (t_[p_] != '<') {
        size_t q = t_.find('<', p_);
        if (q == std::string::npos) q = n;
        if (open.empty())
          for (size_t i = p_; i < q; ++i)
            if (!is_ws(t_[i])) fail(i, "text outside the root element: not an SVG file");
        p_ = q;
        continue;
      }
      if (starts("<!--")) {
        skip_past(p_ + 4, "-->", "comment");
      } else if (starts("<![CDATA[")) {
        if (open.empty()) fail(p_, "CDATA outside the root element");
        skip_past(p_ + 9, "]]>", "CDATA section");
      } else if (starts("<?")) {
        skip_past(p_ + 2, "?>", "processing instruction");
      } else if (starts("<!DOCTYPE")) {
        if (!nodes.empty()) fail(p_, "DOCTYPE after the root element");
        parse_doctype();
      } else if (starts("<!")) {
        fail(p_, "unknown markup '<!'");
      } else if (starts("</")) {
        const size_t at = p_;
        p_ += 2;
        std::string name = read_name();
        skip_ws();
        if (p_ >= n || t_[p_] != '>') fail(at, "malformed end tag </" + preview(name) + ">");
        ++p_;
        if (open.empty()) fail(at, "end tag </" + name + "> without a start tag");
        const XmlNode& top = nodes[open.back()];
        if (top.name != name)
          fail(at, "end tag </" + name + "> does not match <" + top.name + "> opened at line " + std::to_string(top.line));
        open.pop_back();
        if (open.empty()) root_done = true;
      } else {
        const size_t at = p_;
        ++p_;
        XmlNode node;
        node.name = read_name();
        node.line = line_at(at);
        if (root_done) fail(at, "a second root element <" + node.name + ">");
        bool self_close = false;
        for (;;) {
          const size_t before = p_;
          skip_ws();
          if (p_ >= n) fail(at, "tag <" + node.name + "> is not finished: the file is truncated");
          if (t_[p_] == '/') {
            if (p_ + 1 >= n || t_[p_ + 1] != '>') fail(p_, "'/' not followed by '>' in <" + node.name + ">");
            p_ += 2;
            self_close = true;
            break;
          }
          if (t_[p_] == '>') {
            ++p_;
            break;
          }
          if (before == p_) fail(p_, "expected a space before the attribute in <" + node.name + ">");
          std::string an = read_name();
          skip_ws();
          if (p_ >= n || t_[p_] != '=') fail(p_, "attribute '" + an + "' without '=' in <" + node.name + ">");
          ++p_;
          skip_ws();
          if (p_ >= n || (t_[p_] != '"' && t_[p_] != '\'')) fail(p_, "attribute '" + an + "' value is not quoted");
          const char quote = t_[p_];
          const size_t q = t_.find(quote, p_ + 1);
          if (q == std::string::npos) fail(p_, "attribute '" + an + "' value is not closed: the file is truncated");
          std::string_view raw(t_.data() + p_ + 1, q - p_ - 1);
          if (raw.find('<') != std::string_view::npos) fail(p_, "'<' inside the value of attribute '" + an + "'");
          for (const auto& a : node.attrs)
            if (a.first == an) fail(p_, "attribute '" + an + "' given twice in <" + node.name + ">");
          node.attrs.emplace_back(an, decode(raw, p_ + 1));
          p_ = q + 1;
        }
        const int idx = static_cast<int>(nodes.size());
        if (!open.empty()) nodes[open.back()].children.push_back(idx);
        nodes.push_back(std::move(node));
        if (!self_close) {
          if (open.size() >= kMaxDepth) fail(at, "elements nested more than " + std::to_string(kMaxDepth) + " deep");
          open.push_back(idx);
        } else if (open.empty()) {
          root_done = true;
        }
      }
    }
    if (!open.empty()) {
      const XmlNode& top = nodes[open.back()];
      throw ParseError(src_, "<" + top.name + "> (line " + std::to_string(top.line) + ")",
                       "element not closed before the end of the file: the file is truncated");
    }
    if (nodes.empty()) throw ParseError(src_, "", "no XML element: not an SVG file");
    return nodes;
  }

 private:
  static std::string hex(unsigned c) {
    static const char* h = "0123456789abcdef";
    return std::string{h[(c >> 4) & 15], h[c & 15]};
  }

  int line_at(size_t pos) const {
    return static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), pos) - newlines_.begin()) + 1;
  }

  [[noreturn]] void fail(size_t pos, const std::string& msg) const {
    throw ParseError(src_, "line " + std::to_string(line_at(pos)), msg);
  }

  bool starts(const char* s) const { return t_.compare(p_, std::char_traits<char>::length(s), s) == 0; }

  void skip_past(size_t from, const char* end, const char* what) {
    size_t q = t_.find(end, from);
    if (q == std::string::npos) fail(p_, std::string(what) + " is not closed: the file is truncated");
    p_ = q + std::char_traits<char>::length(end);
  }

  void skip_ws() {
    while (p_ < t_.size() && is_ws(t_[p_])) ++p_;
  }

  static bool name_char(char ch, bool first) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalpha(c) || c == '_' || c == ':' || c >= 0x80) return true;
    return !first && (std::isdigit(c) || c == '-' || c == '.');
  }

  std::string read_name() {
    const size_t a = p_;
    while (p_ < t_.size() && name_char(t_[p_], p_ == a)) ++p_;
    if (p_ == a) fail(a, p_ < t_.size() ? "expected a name, got '" + preview(t_.substr(p_, 8)) + "'"
                                         : std::string("expected a name: the file is truncated"));
    return t_.substr(a, p_ - a);
  }

  static void utf8(std::string& out, unsigned long cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  /// Replaces entity and character references; `at` locates `raw` for messages.
  std::string decode(std::string_view raw, size_t at) const {
    std::string out;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      size_t semi = raw.find(';', i);
      if (semi == std::string_view::npos || semi - i > 40) fail(at + i, "'&' that does not start an entity reference");
      std::string name(raw.substr(i + 1, semi - i - 1));
      i = semi;
      if (name.size() > 1 && name[0] == '#') {
        const bool hexa = name[1] == 'x' || name[1] == 'X';
        const std::string digits = name.substr(hexa ? 2 : 1);
        char* endp = nullptr;
        unsigned long cp = digits.empty() ? 0 : std::strtoul(digits.c_str(), &endp, hexa ? 16 : 10);
        if (digits.empty() || *endp != 0 || digits.size() > 8 || cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
          fail(at + i, "bad character reference &" + preview(name) + ";");
        utf8(out, cp);
      } else if (name == "lt") {
        out += '<';
      } else if (name == "gt") {
        out += '>';
      } else if (name == "amp") {
        out += '&';
      } else if (name == "quot") {
        out += '"';
      } else if (name == "apos") {
        out += '\'';
      } else {
        auto it = entities_.find(name);
        if (it == entities_.end()) fail(at + i, "unknown entity &" + preview(name) + ";");
        out += it->second;  // not expanded again: no entity bombs
      }
    }
    return out;
  }

  /// Skips to the '>' that ends a declaration, stepping over quoted strings.
  void skip_declaration() {
    while (p_ < t_.size() && t_[p_] != '>') {
      if (t_[p_] == '"' || t_[p_] == '\'') {
        size_t q = t_.find(t_[p_], p_ + 1);
        if (q == std::string::npos) fail(p_, "unterminated string in the DOCTYPE");
        p_ = q;
      }
      ++p_;
    }
    if (p_ >= t_.size()) fail(p_, "DOCTYPE is not closed: the file is truncated");
    ++p_;
  }

  void parse_doctype() {
    p_ += 9;
    while (p_ < t_.size()) {
      const char c = t_[p_];
      if (c == '>') {
        ++p_;
        return;
      }
      if (c == '"' || c == '\'') {
        size_t q = t_.find(c, p_ + 1);
        if (q == std::string::npos) fail(p_, "unterminated string in the DOCTYPE");
        p_ = q + 1;
        continue;
      }
      if (c != '[') {
        ++p_;
        continue;
      }
      ++p_;  // internal subset
      while (p_ < t_.size() && t_[p_] != ']') {
        if (starts("<!--")) {
          skip_past(p_ + 4, "-->", "comment");
        } else if (starts("<!ENTITY")) {
          p_ += 8;
          skip_ws();
          if (p_ < t_.size() && t_[p_] == '%') {  // parameter entity: not needed for SVG
            skip_declaration();
            continue;
          }
          std::string name = read_name();
          skip_ws();
          if (p_ < t_.size() && (t_[p_] == '"' || t_[p_] == '\'')) {
            const char quote = t_[p_];
            size_t q = t_.find(quote, p_ + 1);
            if (q == std::string::npos) fail(p_, "entity '" + name + "' value is not closed");
            std::string_view raw(t_.data() + p_ + 1, q - p_ - 1);
            if (entities_.size() < 1000 && raw.size() < 4096) {
              std::string v = decode(raw, p_ + 1);
              entities_.emplace(name, v);
            }
            p_ = q + 1;
          }
          skip_declaration();
        } else if (starts("<!") || starts("<?")) {
          skip_declaration();
        } else {
          ++p_;
        }
      }
      if (p_ >= t_.size()) fail(p_, "DOCTYPE internal subset is not closed: the file is truncated");
      ++p_;
    }
    fail(p_, "DOCTYPE is not closed: the file is truncated");
  }

  const std::string& t_;
  const std::string& src_;
  size_t p_ = 0;
  std::vector<size_t> newlines_;
  std::map<std::string, std::string> entities_;
};

// ------------------------------------------------------------------------------------------------
// Geometry helpers

/// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 operator()(const Vec2& p) const { return Vec2(a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f); }
  Affine operator*(const Affine& o) const {  // this ∘ o
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
            a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
  double det() const { return a * d - b * c; }
  /// True when the linear part is a rotation (or reflection) times a uniform scale.
  bool similarity(double& scale) const {
    const double n1 = a * a + b * b, n2 = c * c + d * d, dot = a * c + b * d;
    const double m = std::max(n1, n2);
    if (!(m > 0)) return false;
    if (std::abs(n1 - n2) > 1e-9 * m || std::abs(dot) > 1e-9 * m) return false;
    scale = std::sqrt(n1);
    return true;
  }
  bool finite(double limit) const {
    for (double v : {a, b, c, d, e, f})
      if (!std::isfinite(v) || std::abs(v) > limit) return false;
    return true;
  }
  static Affine translate(double x, double y) { return {1, 0, 0, 1, x, y}; }
  static Affine scale(double x, double y) { return {x, 0, 0, y, 0, 0}; }
};

/// Scans SVG number lists: numbers separated by whitespace and/or commas.
class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}
  void skip_sep() {
    while (i_ < s_.size() && (is_ws(s_[i_]) || s_[i_] == ',')) ++i_;
  }
  bool at_end() {
    skip_sep();
    return i_ >= s_.size();
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void advance() { ++i_; }
  size_t pos() const { return i_; }
  bool starts_number() {
    skip_sep();
    char c = peek();
    return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+';
  }
  /// Parses one number (SVG grammar); false when there is none here. Throws via `bad` for values
  /// that are not finite or out of range.
  bool number(double& v, std::string& bad) {
    skip_sep();
    const size_t a = i_;
    size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    size_t digits = 0;
    while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j, ++digits;
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j, ++digits;
    }
    if (digits == 0) return false;
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      size_t ed = 0;
      while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k, ++ed;
      if (ed > 0) j = k;
    }
    std::string tok(s_.substr(a, j - a));
    if (tok.size() > 64) {
      bad = "number '" + preview(tok) + "' is too long";
      return false;
    }
    v = std::strtod(tok.c_str(), nullptr);
    if (!std::isfinite(v) || std::abs(v) > kMaxNumber) {
      bad = "number '" + preview(tok) + "' is not finite or beyond ±1e9";
      return false;
    }
    i_ = j;
    return true;
  }
  /// An arc flag: a single '0' or '1' (they may run together: "a1 1 0 00 1 1").
  bool flag(bool& f) {
    skip_sep();
    if (peek() == '0' || peek() == '1') {
      f = peek() == '1';
      ++i_;
      return true;
    }
    return false;
  }
  std::string_view rest() const { return s_.substr(std::min(i_, s_.size())); }

 private:
  std::string_view s_;
  size_t i_ = 0;
};

/// One segment of an SVG path in user space.
struct Seg {
  char kind = 'L';  // L, Q, C, A
  Vec2 p0 = Vec2::Zero(), c1 = Vec2::Zero(), c2 = Vec2::Zero(), p1 = Vec2::Zero();
  double rx = 0, ry = 0, phi_rad = 0;
  bool large = false, sweep = false;
};

struct SubPath {
  std::vector<Seg> segs;
  Vec2 start = Vec2::Zero();
  bool closed = false;
};

Seg line_seg(const Vec2& a, const Vec2& b) {
  Seg s;
  s.kind = 'L';
  s.p0 = a;
  s.p1 = b;
  return s;
}

Seg arc_seg(const Vec2& a, const Vec2& b, double rx, double ry, bool large, bool sweep) {
  Seg s;
  s.kind = 'A';
  s.p0 = a;
  s.p1 = b;
  s.rx = rx;
  s.ry = ry;
  s.large = large;
  s.sweep = sweep;
  return s;
}

/// Parses path data (SVG 1.1 §8.3). `fail(message)` must throw.
template <class Fail>
std::vector<SubPath> parse_path_data(std::string_view d, const Fail& fail) {
  std::vector<SubPath> out;
  Scanner sc(d);
  SubPath sub;
  bool have_sub = false;
  Vec2 cur = Vec2::Zero(), start = Vec2::Zero(), last_c = Vec2::Zero(), last_q = Vec2::Zero();
  char cmd = 0, prev = 0;
  std::string bad;
  auto num = [&](const char* what) {
    double v = 0;
    if (!sc.number(v, bad)) {
      if (!bad.empty()) fail(bad);
      fail(std::string("expected ") + what + " for '" + std::string(1, cmd) + "' at character " +
           std::to_string(sc.pos()) + ", got '" + preview(sc.rest().substr(0, 12)) + "'");
    }
    return v;
  };
  auto finish = [&]() {
    if (have_sub && !sub.segs.empty()) out.push_back(std::move(sub));
    sub = SubPath();
    have_sub = false;
  };
  auto begin_if_needed = [&]() {
    if (!have_sub) {
      sub = SubPath();
      sub.start = start;
      have_sub = true;
    }
  };
  auto add = [&](const Seg& s) {
    begin_if_needed();
    if ((s.p1 - s.p0).norm() > 0 || s.kind == 'C' || s.kind == 'Q') sub.segs.push_back(s);
  };
  while (!sc.at_end()) {
    const char c = sc.peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      if (std::string_view("MmZzLlHhVvCcSsQqTtAa").find(c) == std::string_view::npos)
        fail("unknown path command '" + std::string(1, c) + "' at character " + std::to_string(sc.pos()));
      cmd = c;
      sc.advance();
      if (cmd == 'Z' || cmd == 'z') {
        if (prev == 0) fail("path data must start with M");
        if (have_sub) {
          if ((cur - start).norm() > 0) sub.segs.push_back(line_seg(cur, start));
          sub.closed = true;
        }
        finish();
        cur = start;
        prev = 'Z';
        continue;
      }
      if (!sc.starts_number()) fail("'" + std::string(1, cmd) + "' without numbers at character " + std::to_string(sc.pos()));
    } else {
      if (cmd == 0) fail("path data must start with M, got '" + preview(sc.rest().substr(0, 12)) + "'");
      if (cmd == 'Z' || cmd == 'z') fail("numbers after Z at character " + std::to_string(sc.pos()));
    }
    if (prev == 0 && cmd != 'M' && cmd != 'm') fail("path data must start with M");
    const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
    const Vec2 o = rel ? cur : Vec2::Zero();
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    switch (up) {
      case 'M': {
        double x = num("x"), y = num("y");
        finish();
        cur = o + Vec2(x, y);
        start = cur;
        begin_if_needed();
        cmd = rel ? 'l' : 'L';  // further pairs are line-tos
        break;
      }
      case 'L': {
        double x = num("x"), y = num("y");
        Vec2 p = o + Vec2(x, y);
        add(line_seg(cur, p));
        cur = p;
        break;
      }
      case 'H': {
        double x = num("x");
        Vec2 p(rel ? cur.x() + x : x, cur.y());
        add(line_seg(cur, p));
        cur = p;
        break;
      }
      case 'V': {
        double y = num("y");
        Vec2 p(cur.x(), rel ? cur.y() + y : y);
        add(line_seg(cur, p));
        cur = p;
        break;
      }
      case 'C':
      case 'S': {
        Vec2 c1;
        if (up == 'C') {
          double x1 = num("x1"), y1 = num("y1");
          c1 = o + Vec2(x1, y1);
        } else {
          c1 = (prev == 'C' || prev == 'S') ? Vec2(2 * cur - last_c) : cur;
        }
        double x2 = num("x2"), y2 = num("y2"), x = num("x"), y = num("y");
        Seg s;
        s.kind = 'C';
        s.p0 = cur;
        s.c1 = c1;
        s.c2 = o + Vec2(x2, y2);
        s.p1 = o + Vec2(x, y);
        add(s);
        last_c = s.c2;
        cur = s.p1;
        break;
      }
      case 'Q':
      case 'T': {
        Vec2 c1;
        if (up == 'Q') {
          double x1 = num("x1"), y1 = num("y1");
          c1 = o + Vec2(x1, y1);
        } else {
          c1 = (prev == 'Q' || prev == 'T') ? Vec2(2 * cur - last_q) : cur;
        }
        double x = num("x"), y = num("y");
        Seg s;
        s.kind = 'Q';
        s.p0 = cur;
        s.c1 = c1;
        s.p1 = o + Vec2(x, y);
        add(s);
        last_q = c1;
        cur = s.p1;
        break;
      }
      case 'A': {
        double rx = num("rx"), ry = num("ry"), phi = num("x-axis-rotation");
        bool large = false, sweep = false;
        if (!sc.flag(large)) fail("expected the large-arc flag (0 or 1) at character " + std::to_string(sc.pos()));
        if (!sc.flag(sweep)) fail("expected the sweep flag (0 or 1) at character " + std::to_string(sc.pos()));
        double x = num("x"), y = num("y");
        Vec2 p = o + Vec2(x, y);
        Seg s = arc_seg(cur, p, std::abs(rx), std::abs(ry), large, sweep);
        s.phi_rad = phi * kPi / 180;
        if (s.rx == 0 || s.ry == 0) s = line_seg(cur, p);  // SVG: a zero radius draws a line
        add(s);
        cur = p;
        break;
      }
      default:
        break;
    }
    prev = up;
  }
  finish();
  return out;
}

/// Centre parametrisation of an SVG arc (SVG 1.1 F.6.5/F.6.6): centre, radii, start angle, sweep.
struct ArcParams {
  Vec2 center;
  double rx, ry, phi, theta1, dtheta;
};

ArcParams arc_params(const Seg& s) {
  ArcParams a{};
  a.phi = s.phi_rad;
  const double cp = std::cos(a.phi), sp = std::sin(a.phi);
  const Vec2 h = 0.5 * (s.p0 - s.p1);
  const double x1 = cp * h.x() + sp * h.y(), y1 = -sp * h.x() + cp * h.y();
  double rx = s.rx, ry = s.ry;
  const double lam = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lam > 1) {
    rx *= std::sqrt(lam);
    ry *= std::sqrt(lam);
  }
  const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
  if (s.large == s.sweep) coef = -coef;
  const double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
  a.center = Vec2(cp * cxp - sp * cyp, sp * cxp + cp * cyp) + 0.5 * (s.p0 + s.p1);
  a.rx = rx;
  a.ry = ry;
  auto angle = [](const Vec2& u, const Vec2& v) { return std::atan2(cross(u, v), u.dot(v)); };
  const Vec2 u((x1 - cxp) / rx, (y1 - cyp) / ry), v((-x1 - cxp) / rx, (-y1 - cyp) / ry);
  a.theta1 = std::atan2(u.y(), u.x());
  double dt = angle(u, v);
  if (!s.sweep && dt > 0) dt -= 2 * kPi;
  if (s.sweep && dt < 0) dt += 2 * kPi;
  a.dtheta = dt;
  return a;
}

/// Appends the seamnet curves of one segment mapped through m.
void map_segment(const Seg& s, const Affine& m, std::vector<Curve>& out) {
  switch (s.kind) {
    case 'L': out.push_back(Curve::line(m(s.p0), m(s.p1))); return;
    case 'Q': out.push_back(Curve::quadratic(m(s.p0), m(s.c1), m(s.p1))); return;
    case 'C': out.push_back(Curve::cubic(m(s.p0), m(s.c1), m(s.c2), m(s.p1))); return;
    default: break;
  }
  const ArcParams a = arc_params(s);
  double scale = 0;
  if (std::abs(a.rx - a.ry) <= 1e-9 * std::max(a.rx, a.ry) && m.similarity(scale) && std::abs(a.dtheta) < 2 * kPi) {
    const Vec2 c = m(a.center), p0 = m(s.p0);
    const double r = 0.5 * (a.rx + a.ry) * scale;
    const double a0 = std::atan2(p0.y() - c.y(), p0.x() - c.x());
    out.push_back(Curve::arc(c, r, a0, m.det() < 0 ? -a.dtheta : a.dtheta));
    return;
  }
  // Cubic pieces of at most 90°, the standard tangent-length approximation.
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(a.dtheta) / (0.5 * kPi) - 1e-9)));
  const double delta = a.dtheta / n, k = 4.0 / 3.0 * std::tan(delta / 4);
  const double cp = std::cos(a.phi), sp = std::sin(a.phi);
  auto ell = [&](const Vec2& u) {
    return m(a.center + Vec2(cp * a.rx * u.x() - sp * a.ry * u.y(), sp * a.rx * u.x() + cp * a.ry * u.y()));
  };
  Vec2 prev = m(s.p0);
  for (int i = 0; i < n; ++i) {
    const double t0 = a.theta1 + i * delta, t1 = t0 + delta;
    const Vec2 e0(std::cos(t0), std::sin(t0)), e1(std::cos(t1), std::sin(t1));
    const Vec2 d0(-e0.y(), e0.x()), d1(-e1.y(), e1.x());
    const Vec2 q3 = i + 1 == n ? m(s.p1) : ell(e1);
    out.push_back(Curve::cubic(prev, ell(e0 + k * d0), ell(e1 - k * d1), q3));
    prev = q3;
  }
}

struct Length {
  double value = 0;
  std::string unit;  // lower case; "" = px
};

/// px (= user units) per unit; 0 for an unknown unit.
double px_per(const std::string& unit) {
  if (unit.empty() || unit == "px") return 1;
  if (unit == "mm") return 96 / 25.4;
  if (unit == "cm") return 96 / 2.54;
  if (unit == "in") return 96;
  if (unit == "pt") return 96.0 / 72.0;
  if (unit == "pc") return 16;
  if (unit == "q") return 96 / 101.6;
  return 0;
}

// ------------------------------------------------------------------------------------------------
// The drawing

class SvgReader {
 public:
  SvgReader(const std::vector<XmlNode>& nodes, const std::string& source, const SvgReadOptions& options)
      : nodes_(nodes), src_(source), opt_(options) {}

  Pattern read() {
    const XmlNode& root = nodes_[0];
    if (local(root.name) != "svg")
      throw ParseError(src_, describe(root), "the root element is <" + root.name + ">, not <svg>: not an SVG file");
    out_.source = src_;
    out_.garmentcode_loops = false;

    // Viewport in cm, viewBox, and the Y flip.
    std::string unit = "px";
    double w_cm = 0, h_cm = 0;
    bool has_w = false, has_h = false;
    if (const std::string* w = root.attr("width")) has_w = doc_length(*w, root, "width", w_cm, unit);
    if (const std::string* h = root.attr("height")) {
      std::string hu;
      has_h = doc_length(*h, root, "height", h_cm, hu);
      if (!has_w && has_h) unit = hu;
    }
    Affine doc;
    if (const std::string* vb = root.attr("viewBox")) {
      double v[4];
      parse_viewbox(*vb, root, v);
      if (!has_w && !has_h) {
        w_cm = v[2] * kPxCm;
        h_cm = v[3] * kPxCm;
      } else if (!has_w) {
        w_cm = h_cm * v[2] / v[3];
      } else if (!has_h) {
        h_cm = w_cm * v[3] / v[2];
      }
      const std::string* par = root.attr("preserveAspectRatio");
      doc = viewbox_map(v, w_cm, h_cm, par ? *par : "", root);
    } else {
      doc = Affine::scale(kPxCm, kPxCm);
      if (!has_h) h_cm = 0;
    }
    const Affine flip{1, 0, 0, -1, 0, h_cm};
    Affine ctm = flip * doc;
    if (const std::string* t = root.attr("transform")) ctm = ctm * parse_transform(*t, root);
    out_.units_in_meter = 100 * px_per("cm") / px_per(unit == "px" ? "" : unit);

    for (int child : root.children) walk(child, ctm);
    if (hidden_ > 0) out_.warnings.push_back(std::to_string(hidden_) + " hidden element(s) (display:none) not read");
    if (out_.panels.empty())
      throw ParseError(src_, "", "no closed shape (path, polygon, rect, circle, ellipse) in the drawing");
    Json props = Json::object();
    props["source_format"] = "SVG";
    props["source_units"] = unit;
    out_.extra["properties"] = props;
    return std::move(out_);
  }

 private:
  static std::string local(const std::string& name) {
    size_t colon = name.find(':');
    if (colon != std::string::npos && name.compare(0, colon, "svg") == 0) return name.substr(colon + 1);
    return name;
  }

  std::string describe(const XmlNode& n) const {
    std::string s = "<" + n.name;
    if (const std::string* id = n.attr("id")) s += " id=\"" + preview(*id) + "\"";
    return s + "> (line " + std::to_string(n.line) + ")";
  }

  [[noreturn]] void fail(const XmlNode& n, const std::string& msg) const { throw ParseError(src_, describe(n), msg); }

  /// Root width/height: value in cm and its unit. Percentages give false (no size).
  bool doc_length(const std::string& s, const XmlNode& n, const char* what, double& cm, std::string& unit) const {
    Scanner sc(s);
    double v = 0;
    std::string bad;
    if (!sc.number(v, bad)) fail(n, std::string(what) + "='" + preview(s) + "': " + (bad.empty() ? "not a length" : bad));
    std::string u = lower(trim(sc.rest()));
    if (u == "%") return false;
    const double k = px_per(u);
    if (k == 0) fail(n, std::string(what) + "='" + preview(s) + "': unknown unit '" + preview(u) + "' (expected mm, cm, in, px, pt, pc)");
    if (!(v > 0)) fail(n, std::string(what) + "='" + preview(s) + "' must be positive");
    cm = v * k * kPxCm;
    unit = u.empty() ? "px" : u;
    return true;
  }

  /// A shape's length attribute in user units (absolute units convert at 96 px per inch).
  double length(const XmlNode& n, const char* attr, double fallback) const {
    const std::string* s = n.attr(attr);
    if (!s || trim(*s).empty() || trim(*s) == "auto") return fallback;
    Scanner sc(*s);
    double v = 0;
    std::string bad;
    if (!sc.number(v, bad)) fail(n, std::string(attr) + "='" + preview(*s) + "': " + (bad.empty() ? "not a length" : bad));
    std::string u = lower(trim(sc.rest()));
    if (u == "%") fail(n, std::string(attr) + "='" + preview(*s) + "': percentage lengths are not supported");
    const double k = px_per(u);
    if (k == 0) fail(n, std::string(attr) + "='" + preview(*s) + "': unknown unit '" + preview(u) + "'");
    return v * k;
  }

  void parse_viewbox(const std::string& s, const XmlNode& n, double v[4]) const {
    Scanner sc(s);
    std::string bad;
    for (int i = 0; i < 4; ++i)
      if (!sc.number(v[i], bad)) fail(n, "viewBox='" + preview(s) + "': " + (bad.empty() ? "expected 4 numbers" : bad));
    if (!sc.at_end()) fail(n, "viewBox='" + preview(s) + "': expected 4 numbers");
    if (!(v[2] > 0 && v[3] > 0)) fail(n, "viewBox='" + preview(s) + "': width and height must be positive");
  }

  /// viewBox → viewport [0, w] × [0, h] under preserveAspectRatio.
  Affine viewbox_map(const double v[4], double w, double h, const std::string& par, const XmlNode& n) const {
    std::string align = "xmidymid";
    bool slice = false;
    std::string p = lower(trim(par));
    size_t i = 0;
    while (i < p.size()) {
      while (i < p.size() && is_ws(p[i])) ++i;
      size_t j = i;
      while (j < p.size() && !is_ws(p[j])) ++j;
      std::string t = p.substr(i, j - i);
      i = j;
      if (t.empty() || t == "defer") continue;
      if (t == "meet") slice = false;
      else if (t == "slice") slice = true;
      else if (t == "none" || (t.size() == 8 && t[0] == 'x' && t[4] == 'y')) align = t;
      else fail(n, "preserveAspectRatio='" + preview(par) + "' is not understood");
    }
    double sx = w / v[2], sy = h / v[3];
    if (align == "none") return Affine{sx, 0, 0, sy, -v[0] * sx, -v[1] * sy};
    const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
    auto frac = [&](const std::string& a) {
      if (a == "min") return 0.0;
      if (a == "mid") return 0.5;
      if (a == "max") return 1.0;
      fail(n, "preserveAspectRatio='" + preview(par) + "' is not understood");
    };
    const double ax = frac(align.substr(1, 3)), ay = frac(align.substr(5, 3));
    return Affine{s, 0, 0, s, -v[0] * s + ax * (w - v[2] * s), -v[1] * s + ay * (h - v[3] * s)};
  }

  Affine parse_transform(const std::string& s, const XmlNode& n) const {
    Affine m;
    size_t i = 0;
    auto bad = [&](const std::string& why) { fail(n, "transform='" + preview(s) + "': " + why); };
    while (true) {
      while (i < s.size() && (is_ws(s[i]) || s[i] == ',')) ++i;
      if (i >= s.size()) break;
      size_t j = i;
      while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
      const std::string name = s.substr(i, j - i);
      while (j < s.size() && is_ws(s[j])) ++j;
      if (name.empty() || j >= s.size() || s[j] != '(') bad("expected a transform function");
      const size_t close = s.find(')', j);
      if (close == std::string::npos) bad("missing ')'");
      Scanner sc(std::string_view(s).substr(j + 1, close - j - 1));
      std::vector<double> a;
      std::string why;
      double v = 0;
      while (sc.number(v, why)) a.push_back(v);
      if (!why.empty()) bad(why);
      if (!sc.at_end()) bad("bad arguments to " + name);
      auto need = [&](size_t lo, size_t hi) {
        if (a.size() < lo || a.size() > hi) bad(name + " takes " + std::to_string(lo) + (lo == hi ? "" : "–" + std::to_string(hi)) + " numbers");
      };
      Affine t;
      if (name == "matrix") {
        need(6, 6);
        t = {a[0], a[1], a[2], a[3], a[4], a[5]};
      } else if (name == "translate") {
        need(1, 2);
        t = Affine::translate(a[0], a.size() > 1 ? a[1] : 0);
      } else if (name == "scale") {
        need(1, 2);
        t = Affine::scale(a[0], a.size() > 1 ? a[1] : a[0]);
      } else if (name == "rotate") {
        if (a.size() != 1 && a.size() != 3) bad("rotate takes 1 or 3 numbers");
        const double r = a[0] * kPi / 180, c = std::cos(r), sn = std::sin(r);
        t = {c, sn, -sn, c, 0, 0};
        if (a.size() == 3) t = Affine::translate(a[1], a[2]) * t * Affine::translate(-a[1], -a[2]);
      } else if (name == "skewX") {
        need(1, 1);
        t = {1, 0, std::tan(a[0] * kPi / 180), 1, 0, 0};
      } else if (name == "skewY") {
        need(1, 1);
        t = {1, std::tan(a[0] * kPi / 180), 0, 1, 0, 0};
      } else {
        bad("unknown transform '" + preview(name) + "'");
      }
      m = m * t;
      i = close + 1;
    }
    return m;
  }

  bool hidden(const XmlNode& n) const {
    if (const std::string* d = n.attr("display"))
      if (trim(*d) == "none") return true;
    if (const std::string* st = n.attr("style")) {
      size_t i = 0;
      while (i <= st->size()) {
        size_t j = st->find(';', i);
        if (j == std::string::npos) j = st->size();
        std::string decl = st->substr(i, j - i);
        size_t colon = decl.find(':');
        if (colon != std::string::npos && trim(decl.substr(0, colon)) == "display" && trim(decl.substr(colon + 1)) == "none")
          return true;
        i = j + 1;
      }
    }
    return false;
  }

  void walk(int idx, Affine ctm) {
    const XmlNode& n = nodes_[idx];
    const std::string name = local(n.name);
    static const char* kSkip[] = {"defs", "symbol", "clipPath", "mask", "marker", "pattern", "linearGradient",
                                  "radialGradient", "filter", "style", "script", "title", "desc", "metadata",
                                  "text", "image", "foreignObject"};
    for (const char* s : kSkip)
      if (name == s) return;
    if (hidden(n)) {
      ++hidden_;
      return;
    }
    if (const std::string* t = n.attr("transform")) ctm = ctm * parse_transform(*t, n);
    if (!ctm.finite(1e15)) fail(n, "the accumulated transform overflows");
    if (name == "g" || name == "a" || name == "switch") {
      for (int c : n.children) walk(c, ctm);
      return;
    }
    if (name == "svg") {  // nested viewport
      ctm = ctm * Affine::translate(length(n, "x", 0), length(n, "y", 0));
      if (const std::string* vb = n.attr("viewBox")) {
        double v[4];
        parse_viewbox(*vb, n, v);
        const std::string* par = n.attr("preserveAspectRatio");
        ctm = ctm * viewbox_map(v, length(n, "width", v[2]), length(n, "height", v[3]), par ? *par : "", n);
      }
      for (int c : n.children) walk(c, ctm);
      return;
    }
    if (name == "use") {
      out_.warnings.push_back(describe(n) + ": <use> is not supported; skipped");
      return;
    }
    std::vector<SubPath> subs;
    if (name == "path") {
      const std::string* d = n.attr("d");
      if (!d) {
        out_.warnings.push_back(describe(n) + ": <path> without 'd'; skipped");
        return;
      }
      subs = parse_path_data(*d, [&](const std::string& why) { fail(n, "bad path data: " + why); });
    } else if (name == "polygon" || name == "polyline") {
      const std::string* pts = n.attr("points");
      Scanner sc(pts ? std::string_view(*pts) : std::string_view());
      std::vector<Vec2> p;
      std::string bad;
      double x = 0, y = 0;
      while (sc.number(x, bad)) {
        if (!sc.number(y, bad)) {
          if (!bad.empty()) break;
          out_.warnings.push_back(describe(n) + ": odd number of coordinates; the last one ignored");
          break;
        }
        p.emplace_back(x, y);
      }
      if (!bad.empty()) fail(n, "points: " + bad);
      if (!sc.at_end()) fail(n, "points: unexpected '" + preview(sc.rest().substr(0, 12)) + "'");
      SubPath sp;
      if (!p.empty()) sp.start = p.front();
      for (size_t i = 1; i < p.size(); ++i)
        if ((p[i] - p[i - 1]).norm() > 0) sp.segs.push_back(line_seg(p[i - 1], p[i]));
      if (name == "polygon") {
        if (p.size() >= 2 && (p.back() - p.front()).norm() > 0) sp.segs.push_back(line_seg(p.back(), p.front()));
        sp.closed = true;
      }
      subs.push_back(std::move(sp));
    } else if (name == "rect") {
      const double x = length(n, "x", 0), y = length(n, "y", 0), w = length(n, "width", 0), h = length(n, "height", 0);
      if (!(w > 0 && h > 0)) {
        out_.warnings.push_back(describe(n) + ": <rect> without a positive width and height; skipped");
        return;
      }
      double rx = length(n, "rx", -1), ry = length(n, "ry", -1);
      if (rx < 0 && ry < 0) rx = ry = 0;
      else if (rx < 0) rx = ry;
      else if (ry < 0) ry = rx;
      rx = std::min(rx, 0.5 * w);
      ry = std::min(ry, 0.5 * h);
      SubPath sp;
      sp.closed = true;
      sp.start = Vec2(x + rx, y);
      auto L = [&](Vec2 a, Vec2 b) {
        if ((b - a).norm() > 0) sp.segs.push_back(line_seg(a, b));
      };
      auto A = [&](Vec2 a, Vec2 b) {
        if (rx > 0 && ry > 0) sp.segs.push_back(arc_seg(a, b, rx, ry, false, true));
      };
      L({x + rx, y}, {x + w - rx, y});
      A({x + w - rx, y}, {x + w, y + ry});
      L({x + w, y + ry}, {x + w, y + h - ry});
      A({x + w, y + h - ry}, {x + w - rx, y + h});
      L({x + w - rx, y + h}, {x + rx, y + h});
      A({x + rx, y + h}, {x, y + h - ry});
      L({x, y + h - ry}, {x, y + ry});
      A({x, y + ry}, {x + rx, y});
      subs.push_back(std::move(sp));
    } else if (name == "circle" || name == "ellipse") {
      const double cx = length(n, "cx", 0), cy = length(n, "cy", 0);
      double rx, ry;
      if (name == "circle") {
        rx = ry = length(n, "r", 0);
      } else {
        rx = length(n, "rx", -1);
        ry = length(n, "ry", -1);
        if (rx < 0) rx = ry;
        if (ry < 0) ry = rx;
      }
      if (!(rx > 0 && ry > 0)) {
        out_.warnings.push_back(describe(n) + ": <" + name + "> without a positive radius; skipped");
        return;
      }
      SubPath sp;
      sp.closed = true;
      const Vec2 c(cx, cy);
      const Vec2 q[4] = {c + Vec2(rx, 0), c + Vec2(0, ry), c - Vec2(rx, 0), c - Vec2(0, ry)};
      sp.start = q[0];
      for (int i = 0; i < 4; ++i) sp.segs.push_back(arc_seg(q[i], q[(i + 1) % 4], rx, ry, false, true));
      subs.push_back(std::move(sp));
    } else if (name == "line") {
      out_.warnings.push_back(describe(n) + ": <line> is open; skipped");
      return;
    } else {
      return;  // unknown elements (sodipodi:namedview, …) draw nothing we read
    }
    add_panels(n, subs, ctm);
  }

  void add_panels(const XmlNode& n, std::vector<SubPath>& subs, const Affine& ctm) {
    std::string base;
    if (const std::string* l = n.attr("inkscape:label")) base = trim(*l);
    if (base.empty())
      if (const std::string* id = n.attr("id")) base = trim(*id);
    int open = 0;
    for (SubPath& sp : subs) {
      if (sp.segs.empty()) continue;
      // Closed when it says so, or when it ends where it starts.
      Vec2 lo = sp.start, hi = sp.start;
      for (const Seg& s : sp.segs) {
        for (const Vec2& p : {s.p0, s.p1}) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
      }
      const double tol_user = 1e-6 * (hi - lo).norm();
      if (!sp.closed && (sp.segs.back().p1 - sp.start).norm() <= tol_user) sp.closed = true;
      if (!sp.closed) {
        ++open;
        continue;
      }
      std::vector<Curve> curves;
      for (const Seg& s : sp.segs) map_segment(s, ctm, curves);
      Vec2 clo(1e300, 1e300), chi(-1e300, -1e300);
      for (const Curve& c : curves)
        for (const Vec2& p : {c.start(), c.end()}) {
          clo = clo.cwiseMin(p);
          chi = chi.cwiseMax(p);
        }
      const double diag = (chi - clo).norm();
      const double tol = 1e-9 * diag;
      // Drop zero-length pieces; close a float-sized gap at the end.
      std::vector<Curve> kept;
      for (const Curve& c : curves) {
        bool degenerate = (c.end() - c.start()).norm() <= tol;
        if (degenerate && c.kind() == CurveKind::kCubic)
          degenerate = (c.control(0) - c.start()).norm() <= tol && (c.control(1) - c.start()).norm() <= tol;
        else if (degenerate && c.kind() == CurveKind::kQuadratic)
          degenerate = (c.control(0) - c.start()).norm() <= tol;
        if (!degenerate) kept.push_back(c);
      }
      if (!kept.empty() && (kept.back().end() - kept.front().start()).norm() > tol)
        kept.push_back(Curve::line(kept.back().end(), kept.front().start()));
      if (kept.size() == 1) {  // one curve from a point back to itself: two edges for a loop
        auto halves = kept.front().split(0.5);
        kept = {halves.first, halves.second};
      }
      const std::string label = base.empty() ? "panel_" + std::to_string(out_.panels.size()) : base;
      if (kept.size() < 2 || !std::isfinite(diag)) {
        out_.warnings.push_back(describe(n) + ": degenerate shape skipped");
        continue;
      }
      Panel p;
      p.name = unique_name(label);
      const int m = static_cast<int>(kept.size());
      for (int k = 0; k < m; ++k) {
        p.vertices.push_back(kept[k].start());
        Edge e;
        e.v0 = k;
        e.v1 = (k + 1) % m;
        e.curve = kept[k];
        p.edges.push_back(std::move(e));
      }
      const double area = p.signed_area();
      if (!(std::abs(area) > 1e-12 * diag * diag)) {
        out_.warnings.push_back(describe(n) + ": shape with zero area skipped");
        used_.erase(p.name);
        continue;
      }
      validate_panel(p);
      const std::string why = find_self_intersection(p);
      if (!why.empty()) {
        if (opt_.strict) fail(n, "boundary intersects itself: " + why);
        out_.warnings.push_back(describe(n) + ": boundary intersects itself: " + why);
      }
      out_.panels.push_back(std::move(p));
    }
    if (open > 0) out_.warnings.push_back(describe(n) + ": " + std::to_string(open) + " open (sub)path(s) skipped");
  }

  std::string unique_name(const std::string& base) {
    std::string name = base;
    for (int k = 2; used_.count(name); ++k) name = base + "_" + std::to_string(k);
    used_.insert({name, 1});
    return name;
  }

  const std::vector<XmlNode>& nodes_;
  const std::string& src_;
  const SvgReadOptions& opt_;
  Pattern out_;
  std::map<std::string, int> used_;
  int hidden_ = 0;
};

}  // namespace

Pattern parse_svg(const std::string& text, const std::string& source, const SvgReadOptions& options) {
  const std::vector<XmlNode> nodes = XmlParser(text, source).parse();
  return SvgReader(nodes, source, options).read();
}

Pattern read_svg(const std::string& path, const SvgReadOptions& options) {
  const std::string text = read_input_file(path);
  return parse_svg(text, path, options);
}

}  // namespace seamnet
