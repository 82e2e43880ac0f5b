#include "io/obj_reader.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <unordered_set>

#include "core/error.h"

namespace jz::io {
namespace {

// Statements of the OBJ specification (and common extensions) that carry no geometry we use.
const std::unordered_set<std::string_view>& ignoredStatements() {
  static const std::unordered_set<std::string_view> s = {
      "vp", "l", "p", "g", "o", "s", "mg", "usemtl", "mtllib", "usemap", "maplib", "cstype",
      "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp",
      "end", "con", "bevel", "c_interp", "d_interp", "lod", "shadow_obj", "trace_obj", "ctech",
      "stech", "call", "csh", "res"};
  return s;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  RawMesh run() {
    std::size_t pos = 0;
    while (pos < text_.size()) {
      std::size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      ++line_;
      parseLine(text_.substr(pos, end - pos));
      pos = end + 1;
    }
    // Positive indices may refer forward; all are checked once every vertex is known.
    const int n = int(out_.positions.size());
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const Pending& p = pending_[i];
      if (p.index > n)
        fail(p.line, "face index " + std::to_string(p.index) + " is past the last vertex (the file has " +
                         std::to_string(n) + ")");
    }
    for (auto& t : out_.triangles)
      for (int& v : t)
        if (v > 0) v -= 1;
        else v = -v - 1;  // already resolved (stored as -(index + 1))
    return std::move(out_);
  }

 private:
  struct Pending {
    int index;  // 1-based, positive
    int line;
  };

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw Error(ErrorCode::ParseError, name_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  // Splits at whitespace; '#' starts a comment.
  void tokenize(std::string_view line) {
    tokens_.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isSpace(line[i])) ++i;
      if (i >= line.size() || line[i] == '#') break;
      std::size_t j = i;
      while (j < line.size() && !isSpace(line[j]) && line[j] != '#') ++j;
      tokens_.push_back(line.substr(i, j - i));
      i = j;
    }
  }

  double number(std::string_view tok) const {
    std::string_view t = tok;
    if (!t.empty() && t[0] == '+') t.remove_prefix(1);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    // (append, not "'" + a temporary string: GCC 12's -Wrestrict warns falsely on that.)
    if (ptr != t.data() + t.size() || t.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range))
      fail(std::string("'").append(tok) + "' is not a number");
    if (ec == std::errc::result_out_of_range) {
      // Underflow (1e-400) reads as the nearest double, overflow (1e999) is refused.
      value = std::strtod(std::string(t).c_str(), nullptr);
      if (!std::isfinite(value)) fail("coordinate '" + std::string(tok) + "' overflows a double");
    }
    if (!std::isfinite(value)) fail("coordinate '" + std::string(tok) + "' is not a finite number");
    return value;
  }

  long integer(std::string_view tok, std::string_view whole) const {
    long value = 0;
    const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
    if (tok.empty() || ec != std::errc() || ptr != tok.data() + tok.size())
      fail("face corner '" + std::string(whole) + "' is not an index (expected v, v/vt, v//vn or v/vt/vn)");
    return value;
  }

  // Resolves one face corner to the stored form: positive 1-based (checked later) or
  // -(index + 1) for a relative index resolved now.
  int corner(std::string_view tok) {
    const std::size_t slash = tok.find('/');
    const std::string_view v = tok.substr(0, slash);
    const long idx = integer(v, tok);
    if (slash != std::string_view::npos) {
      // vt and vn indices: checked for form only (we do not use them).
      std::string_view rest = tok.substr(slash + 1);
      const std::size_t slash2 = rest.find('/');
      const std::string_view vt = rest.substr(0, slash2);
      if (!vt.empty()) integer(vt, tok);
      if (slash2 != std::string_view::npos) {
        const std::string_view vn = rest.substr(slash2 + 1);
        if (vn.empty() && vt.empty()) fail("face corner '" + std::string(tok) + "' is malformed");
        if (!vn.empty()) integer(vn, tok);
      }
    }
    const long n = long(out_.positions.size());
    if (idx == 0) fail("face index 0 (OBJ indices start at 1; negative ones count back)");
    if (idx < 0) {
      if (-idx > n)
        fail("relative face index " + std::to_string(idx) + " reaches before the first vertex (" +
             std::to_string(n) + " read so far)");
      return -int(n + idx) - 1;
    }
    if (idx > std::numeric_limits<int>::max() / 2) fail("face index " + std::string(v) + " is too large");
    pending_.push_back({int(idx), line_});
    return int(idx);
  }

  void parseLine(std::string_view line) {
    tokenize(line);
    if (tokens_.empty()) return;
    const std::string_view kw = tokens_[0];
    const std::size_t args = tokens_.size() - 1;
    if (kw == "v") {
      // x y z, optionally w, or x y z r g b (a common vertex-colour extension).
      if (args != 3 && args != 4 && args != 6)
        fail("a vertex needs 3 coordinates (x y z), got " + std::to_string(args));
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = number(tokens_[1 + k]);
      for (std::size_t k = 4; k <= args; ++k) number(tokens_[k]);
      out_.positions.push_back(p);
    } else if (kw == "vt" || kw == "vn") {
      if (args < 1 || args > 4) fail("'" + std::string(kw) + "' needs 1 to 3 numbers");
      for (std::size_t k = 1; k <= args; ++k) number(tokens_[k]);
    } else if (kw == "f" || kw == "fo") {
      if (args < 3) fail("a face needs at least 3 vertices, got " + std::to_string(args));
      corners_.clear();
      for (std::size_t k = 1; k <= args; ++k) corners_.push_back(corner(tokens_[k]));
      // A fan from the first corner, as OpenMesh triangulates polygons.
      for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {
        out_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
        out_.triangleLine.push_back(line_);
      }
    } else if (!ignoredStatements().count(kw)) {
      fail("unknown statement '" + std::string(kw.substr(0, 40)) + "'");
    }
  }

  std::string_view text_;
  const std::string& name_;
  int line_ = 0;
  RawMesh out_;
  std::vector<std::string_view> tokens_;
  std::vector<int> corners_;
  std::vector<Pending> pending_;
};

}  // namespace

RawMesh parseObj(std::string_view text, const std::string& name) { return Parser(text, name).run(); }

}  // namespace jz::io
