#include "io/openmesh_precheck.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace jz::io {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The file as lines ('\n'-terminated, numbered from 1) from some offset on; no copies.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  // False at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  // The next line with anything but whitespace on it.
  bool nextNonBlank(std::string_view& line) {
    while (next(line))
      if (line.find_first_not_of(" \t\r\f\v") != std::string_view::npos) return true;
    return false;
  }
  [[nodiscard]] int number() const { return number_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

// Whitespace-separated tokens of one line, read in turn.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : line_(line) {}
  bool next(std::string_view& tok) {
    while (pos_ < line_.size() && isBlank(line_[pos_])) ++pos_;
    if (pos_ >= line_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < line_.size() && !isBlank(line_[pos_])) ++pos_;
    tok = line_.substr(start, pos_ - start);
    return true;
  }
  std::size_t count() const {
    Tokens copy(line_);
    std::string_view t;
    std::size_t n = 0;
    while (copy.next(t)) ++n;
    return n;
  }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

// What an error message shows of a token: short, printable.
std::string shown(std::string_view tok) {
  std::string s;
  for (char c : tok.substr(0, 24)) s += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (tok.size() > 24) s += "...";
  return "'" + s + "'";
}

bool parseUnsigned(std::string_view tok, std::uint64_t max, std::uint64_t& out) {
  if (tok.empty() || tok[0] < '0' || tok[0] > '9') return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && out <= max;
}

bool parseSigned(std::string_view tok, std::int64_t min, std::int64_t max, std::int64_t& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && out >= min && out <= max;
}

// A finite number no larger in magnitude than max (OpenMesh reads OFF coordinates and PLY
// float properties into a float: a larger one fails the stream).
bool parseReal(std::string_view tok, double max) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  double v = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && std::isfinite(v) && std::abs(v) <= max;
}

constexpr double kFloatMax = std::numeric_limits<float>::max();
constexpr std::uint64_t kMaxCount = std::numeric_limits<std::int32_t>::max();  // OpenMesh handles are int

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
  throw Error(ErrorCode::ParseError, name + ":" + std::to_string(line) + ": " + what);
}

// ---- PLY ------------------------------------------------------------------------------------

enum class PlyFormat { Ascii, BinaryLittle, BinaryBig };

struct PlyType {
  int bytes = 0;  // 0: unknown name
  bool isFloat = false, isSigned = false;
};

PlyType plyType(std::string_view n) {
  if (n == "char" || n == "int8") return {1, false, true};
  if (n == "uchar" || n == "uint8") return {1, false, false};
  if (n == "short" || n == "int16") return {2, false, true};
  if (n == "ushort" || n == "uint16") return {2, false, false};
  if (n == "int" || n == "int32") return {4, false, true};
  if (n == "uint" || n == "uint32") return {4, false, false};
  if (n == "float" || n == "float32") return {4, true, true};
  if (n == "double" || n == "float64") return {8, true, true};
  return {};
}

struct PlyProperty {
  std::string name;
  PlyType type;          // the value's (a list's items)
  PlyType countType{};   // bytes == 0: not a list
  [[nodiscard]] bool isList() const { return countType.bytes != 0; }
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;  // of its "element" line
  std::vector<PlyProperty> properties;
};

bool plyValue(std::string_view tok, const PlyType& t) {
  if (t.isFloat) return parseReal(tok, t.bytes == 4 ? kFloatMax : std::numeric_limits<double>::max());
  if (t.isSigned) {
    const std::int64_t hi = (std::int64_t(1) << (8 * t.bytes - 1)) - 1;
    std::int64_t v = 0;
    return parseSigned(tok, -hi - 1, hi, v);
  }
  std::uint64_t v = 0;
  return parseUnsigned(tok, (std::uint64_t(1) << (8 * t.bytes)) - 1, v);
}

// A list's count read from its ascii token (false when it is not a count of that type).
bool plyCount(std::string_view tok, const PlyType& t, std::uint64_t& n) {
  if (t.isFloat) return false;
  std::int64_t v = 0;
  if (!parseSigned(tok, 0, (std::int64_t(1) << (8 * t.bytes - (t.isSigned ? 1 : 0))) - 1, v)) return false;
  n = std::uint64_t(v);
  return true;
}

std::uint64_t readBinaryCount(std::string_view body, std::size_t at, const PlyType& t, bool big, bool& negative) {
  std::uint64_t v = 0;
  for (int k = 0; k < t.bytes; ++k) {
    const std::uint64_t b = static_cast<unsigned char>(body[at + std::size_t(big ? k : t.bytes - 1 - k)]);
    v = (v << 8) | b;
  }
  negative = t.isSigned && (v >> (8 * t.bytes - 1)) != 0;
  return v;
}

void checkPlyAsciiBody(const std::vector<PlyElement>& elements, Lines& lines, const std::string& name) {
  std::string_view line;
  for (const PlyElement& e : elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::string which = e.name + " " + std::to_string(i);  // numbered from 0, as faces refer to vertices
      if (!lines.nextNonBlank(line))
        fail(name, lines.number(), "the file ends at " + which + ", but the header (line " + std::to_string(e.line) +
                                       ") declares " + std::to_string(e.count) + " " + e.name + " elements");
      Tokens toks(line);
      std::string_view tok;
      for (const PlyProperty& p : e.properties) {
        std::uint64_t n = 1;
        if (p.isList()) {
          if (!toks.next(tok)) fail(name, lines.number(), which + ": no count for its list '" + p.name + "'");
          if (!plyCount(tok, p.countType, n))
            fail(name, lines.number(), which + ": the count " + shown(tok) + " of its list '" + p.name +
                                           "' is not a count of its declared type");
        }
        for (std::uint64_t k = 0; k < n; ++k) {
          if (!toks.next(tok))
            fail(name, lines.number(), which + ": fewer values than its properties" +
                                           (p.isList() ? " and list counts" : std::string()) + " declare (" +
                                           "'" + p.name + "' is missing)");
          if (!plyValue(tok, p.type))
            fail(name, lines.number(), which + ": " + shown(tok) + " is not a valid value of '" + p.name + "'");
        }
      }
      if (toks.next(tok))
        fail(name, lines.number(), which + ": more values than its properties declare (from " + shown(tok) + " on)");
    }
  }
  if (lines.nextNonBlank(line)) fail(name, lines.number(), "more data after the last element the header declares");
}

void checkPlyBinaryBody(const std::vector<PlyElement>& elements, std::string_view body, bool big,
                        const std::string& name) {
  std::size_t at = 0;
  const auto short_ = [&](const PlyElement& e, std::uint64_t i) {
    fail(name, e.line, "the binary data ends inside " + e.name + " " + std::to_string(i) + " of the " +
                           std::to_string(e.count) + " this line declares (" + std::to_string(body.size()) +
                           " bytes after the header)");
  };
  for (const PlyElement& e : elements) {
    bool hasList = false;
    std::uint64_t row = 0;
    for (const PlyProperty& p : e.properties) {
      hasList |= p.isList();
      row += std::uint64_t(p.type.bytes);
    }
    if (!hasList) {  // fixed size: one multiplication, however large the count
      const std::uint64_t need = e.count * row;
      if (need > body.size() - at) short_(e, (body.size() - at) / row);
      at += std::size_t(need);
      continue;
    }
    // Each entry takes at least a list count's byte: at most one iteration per byte left.
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) {
        std::uint64_t n = 1;
        if (p.isList()) {
          if (std::size_t(p.countType.bytes) > body.size() - at) short_(e, i);
          bool negative = false;
          n = readBinaryCount(body, at, p.countType, big, negative);
          if (negative)
            fail(name, e.line, e.name + " " + std::to_string(i) + ": its list '" + p.name + "' has a negative count");
          at += std::size_t(p.countType.bytes);
        }
        if (n > (body.size() - at) / std::uint64_t(p.type.bytes)) short_(e, i);
        at += std::size_t(n * std::uint64_t(p.type.bytes));
      }
  }
  if (at != body.size())
    fail(name, elements.empty() ? 1 : elements.back().line,
         std::to_string(body.size() - at) + " bytes after the last element the header declares (the header accounts for " +
             std::to_string(at) + " of the " + std::to_string(body.size()) + " bytes of binary data)");
}

}  // namespace

void checkOffStructure(std::string_view bytes, const std::string& name) {
  Lines lines(bytes);
  std::string_view line, tok;
  // OpenMesh takes the first line as the header and reads the counts after it, whatever it says.
  if (!lines.next(line)) fail(name, 1, "empty file (expected an OFF header)");
  {
    Tokens toks(line);
    std::string_view kw;
    if (!toks.next(kw)) fail(name, 1, "expected an OFF header ([ST][C][N]OFF) on the first line, found an empty line");
    std::string_view k = kw;
    if (k.substr(0, 2) == "ST") k.remove_prefix(2);
    if (k.substr(0, 1) == "C") k.remove_prefix(1);
    if (k.substr(0, 1) == "N") k.remove_prefix(1);
    if (k == "4OFF" || k == "nOFF" || k == "4nOFF")
      fail(name, 1, "only 3-dimensional OFF is supported, not " + shown(kw));
    if (k != "OFF") fail(name, 1, "expected an OFF header ([ST][C][N]OFF) on the first line, found " + shown(kw));
    if (toks.next(tok)) {
      if (tok == "BINARY") fail(name, 1, "binary OFF is not supported (save it as ASCII OFF, PLY or OBJ)");
      fail(name, 1, "the counts go on the line after " + shown(kw) + " (found " + shown(tok) + " after it)");
    }
  }
  const auto noComment = [&](std::string_view l) {
    const std::size_t at = l.find_first_not_of(" \t\r\f\v");
    if (at != std::string_view::npos && l[at] == '#')
      fail(name, lines.number(), "comments after the header are not supported in OFF files");
  };
  if (!lines.nextNonBlank(line)) fail(name, lines.number() + 1, "the file ends before the vertex, face and edge counts");
  noComment(line);
  std::uint64_t nV = 0, nF = 0, nE = 0;
  {
    Tokens toks(line);
    std::string_view a, b, c;
    if (toks.count() != 3 || !toks.next(a) || !toks.next(b) || !toks.next(c) || !parseUnsigned(a, kMaxCount, nV) ||
        !parseUnsigned(b, kMaxCount, nF) || !parseUnsigned(c, std::numeric_limits<std::uint32_t>::max(), nE))
      fail(name, lines.number(), "expected the vertex, face and edge counts (three whole numbers)");
  }
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n"); the last
  // line may lack its newline.
  const std::uint64_t left = bytes.size() - std::min(bytes.size(), lines.offset());
  if (6 * nV + 8 * nF > left + 1)
    fail(name, lines.number(), "the header claims " + std::to_string(nV) + " vertices and " + std::to_string(nF) +
                                   " faces, more than the " + std::to_string(left) + " bytes after it can hold");
  for (std::uint64_t v = 0; v < nV; ++v) {
    if (!lines.nextNonBlank(line))
      fail(name, lines.number(), "the file ends after " + std::to_string(v) + " of the " + std::to_string(nV) +
                                     " vertices the header declares");
    noComment(line);
    Tokens toks(line);
    for (int k = 0; toks.next(tok); ++k)
      if (!parseReal(tok, k < 3 ? kFloatMax : std::numeric_limits<double>::max()))
        fail(name, lines.number(), "vertex " + std::to_string(v) + ": " + shown(tok) +
                                       (k < 3 ? " is not a finite coordinate (within a float's range)" : " is not a number"));
    if (Tokens(line).count() < 3)
      fail(name, lines.number(), "vertex " + std::to_string(v) + ": expected 3 coordinates on its line");
  }
  for (std::uint64_t f = 0; f < nF; ++f) {
    if (!lines.nextNonBlank(line))
      fail(name, lines.number(), "the file ends after " + std::to_string(f) + " of the " + std::to_string(nF) +
                                     " faces the header declares");
    noComment(line);
    Tokens toks(line);
    std::uint64_t n = 0;
    toks.next(tok);
    if (!parseUnsigned(tok, kMaxCount, n))
      fail(name, lines.number(), "face " + std::to_string(f) + ": " + shown(tok) + " is not a corner count");
    if (n < 3) fail(name, lines.number(), "face " + std::to_string(f) + " has " + std::to_string(n) + " corners (at least 3)");
    const std::size_t have = Tokens(line).count() - 1;
    if (have < n)
      fail(name, lines.number(), "face " + std::to_string(f) + " has " + std::to_string(n) + " corners, but only " +
                                     std::to_string(have) + " vertex indices on its line");
    if (have > n)
      fail(name, lines.number(), "face " + std::to_string(f) + ": values after its " + std::to_string(n) +
                                     " corners (face colours are not read; remove them)");
    for (std::uint64_t k = 0; k < n; ++k) {
      toks.next(tok);
      std::uint64_t idx = 0;
      if (!parseUnsigned(tok, std::numeric_limits<std::uint64_t>::max(), idx))
        fail(name, lines.number(), "face " + std::to_string(f) + ": " + shown(tok) + " is not a vertex index");
      if (idx >= nV)
        fail(name, lines.number(), "face " + std::to_string(f) + " refers to vertex " + std::string(tok) +
                                       ", but the file has " + std::to_string(nV) + " vertices (numbered from 0)");
    }
  }
  if (lines.nextNonBlank(line))
    fail(name, lines.number(), "more data after the " + std::to_string(nF) + " faces the header declares");
}

void checkPlyStructure(std::string_view bytes, const std::string& name) {
  Lines lines(bytes);
  std::string_view line, tok;
  if (!lines.next(line) || Tokens(line).count() != 1 || (Tokens(line).next(tok), tok != "ply"))
    fail(name, 1, "expected 'ply' on the first line");
  bool haveFormat = false, ended = false, crlfEnd = false;
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  while (!ended && lines.next(line)) {
    const int at = lines.number();
    Tokens toks(line);
    std::string_view kw;
    if (!toks.next(kw)) fail(name, at, "empty line in the header");
    const std::size_t n = Tokens(line).count();
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      std::string_view f, v;
      toks.next(f);
      toks.next(v);
      if (haveFormat) fail(name, at, "a second format line");
      if (n != 3 || v != "1.0") fail(name, at, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (f == "ascii") format = PlyFormat::Ascii;
      else if (f == "binary_little_endian") format = PlyFormat::BinaryLittle;
      else if (f == "binary_big_endian") format = PlyFormat::BinaryBig;
      else fail(name, at, "unknown format " + shown(f));
      haveFormat = true;
    } else if (kw == "element") {
      std::string_view en, c;
      toks.next(en);
      toks.next(c);
      PlyElement e;
      if (n != 3 || !parseUnsigned(c, kMaxCount, e.count))
        fail(name, at, "expected 'element NAME COUNT' with a whole-number count below 2^31");
      e.name = std::string(en);
      e.line = at;
      elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (elements.empty()) fail(name, at, "a property before any element");
      PlyProperty p;
      std::string_view t, pn;
      toks.next(t);
      if (t == "list") {
        std::string_view ct, it;
        toks.next(ct);
        toks.next(it);
        toks.next(pn);
        p.countType = plyType(ct);
        p.type = plyType(it);
        if (n != 5 || p.countType.bytes == 0 || p.type.bytes == 0 || p.countType.isFloat)
          fail(name, at, "expected 'property list COUNT_TYPE ITEM_TYPE NAME' with known types, an integer count type");
      } else {
        toks.next(pn);
        p.type = plyType(t);
        if (n != 3 || p.type.bytes == 0) fail(name, at, "expected 'property TYPE NAME' with a known type, found " + shown(t));
      }
      p.name = std::string(pn);
      elements.back().properties.push_back(std::move(p));
    } else if (kw == "end_header") {
      if (n != 1) fail(name, at, "end_header followed by more on its line");
      ended = true;
      crlfEnd = !line.empty() && line.back() == '\r';
    } else {
      fail(name, at, "unknown header line starting with " + shown(kw));
    }
  }
  if (!ended) fail(name, lines.number(), "the header has no end_header line");
  if (!haveFormat) fail(name, lines.number(), "the header has no format line");
  bool haveVertex = false;
  for (const PlyElement& e : elements) {
    if (e.count > 0 && e.properties.empty()) fail(name, e.line, "element '" + e.name + "' has no properties");
    const auto scalar = [&](const char* p) {
      for (const auto& q : e.properties)
        if (q.name == p && !q.isList()) return true;
      return false;
    };
    if (e.name == "vertex") {
      if (haveVertex) fail(name, e.line, "a second vertex element");
      haveVertex = true;
      if (!scalar("x") || !scalar("y") || !scalar("z"))
        fail(name, e.line, "the vertex element needs scalar properties x, y and z");
    }
    if (e.name == "face") {
      bool list = false;
      for (const auto& q : e.properties) list |= q.isList() && (q.name == "vertex_indices" || q.name == "vertex_index");
      if (!list) fail(name, e.line, "the face element needs a list property vertex_indices");
    }
  }
  if (!haveVertex) fail(name, lines.number(), "the header declares no vertex element");
  // The header's counts against the bytes after it, before any walk: an ascii value takes at
  // least a byte and a separator (the last one may lack its separator), a binary entry at least
  // its scalars and list counts.
  const std::uint64_t dataBytes = bytes.size() - std::min(bytes.size(), lines.offset());
  std::uint64_t minBytes = 0;
  for (const PlyElement& e : elements) {
    std::uint64_t entry = 0;
    for (const PlyProperty& p : e.properties)
      entry += format == PlyFormat::Ascii ? 2 : std::uint64_t(p.isList() ? p.countType.bytes : p.type.bytes);
    minBytes += e.count * entry;
    if (minBytes > dataBytes + (format == PlyFormat::Ascii ? 1 : 0))
      fail(name, e.line, "the header claims " + std::to_string(e.count) + " " + e.name + " elements, more than the " +
                             std::to_string(dataBytes) + " bytes after it can hold");
  }
  if (format == PlyFormat::Ascii) {
    checkPlyAsciiBody(elements, lines, name);
    return;
  }
  // OpenMesh starts the binary data one byte after "end_header": a CR before the LF would
  // shift every value by one byte.
  if (crlfEnd) fail(name, lines.number(), "end_header ends with CR LF: the binary data after it would be misread");
  const std::string_view body = bytes.substr(std::min(bytes.size(), lines.offset()));
  // The last header line may have ended without a newline: then there is no data at all.
  checkPlyBinaryBody(elements, lines.offset() > bytes.size() ? std::string_view() : body,
                     format == PlyFormat::BinaryBig, name);
}

}  // namespace jz::io
