// The path-data, transform and number-list grammars of SVG 1.1 (§8.3.9 BNF, §7.6), written
// out by hand: Debian packages no SVG geometry parser, only renderers.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "pattern/svg_design.h"

namespace jz::pattern {

double Affine2::maxStretch() const {
  const double t = a * a + b * b + c * c + d * d;
  const double D = det();
  return std::sqrt(0.5 * (t + std::sqrt(std::max(0.0, t * t - 4 * D * D))));
}

std::string SvgShape::name() const {
  return element + (id.empty() ? "" : " '" + id + "'") + " (line " + std::to_string(line) + ")";
}

std::uint64_t contentHash(const SvgDesign& design) {
  std::uint64_t h = 1469598103934665603ull;
  auto bytes = [&](const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  auto num = [&](double v) { bytes(&v, sizeof v); };
  auto vec = [&](const Vec2& v) { num(v.x), num(v.y); };
  for (const SvgShape& s : design.shapes) {
    const int rule = int(s.fillRule);
    bytes(&rule, sizeof rule);
    for (double v : {s.transform.a, s.transform.b, s.transform.c, s.transform.d, s.transform.e, s.transform.f}) num(v);
    for (const Subpath& sp : s.subpaths) {
      vec(sp.start);
      bytes(&sp.closed, sizeof sp.closed);
      for (const PathSegment& g : sp.segments) {
        const int k = int(g.kind);
        bytes(&k, sizeof k);
        vec(g.p0), vec(g.p1), vec(g.p2), vec(g.p3), vec(g.centre), vec(g.radii);
        num(g.phi), num(g.theta0), num(g.dtheta);
      }
      bytes("|", 1);
    }
    bytes("#", 1);
  }
  return h;
}

namespace {

// A cursor over the text with the small lexical rules every grammar here shares.
class Scanner {
 public:
  Scanner(std::string_view s, const std::string& what, const char* grammar)
      : s_(s), what_(what), grammar_(grammar) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(ErrorCode::ParseError, what_ + ": " + grammar_ + ": " + problem +
                                           " at character " + std::to_string(i_ + 1));
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  // Whitespace with at most one comma.
  void skipSeparator() {
    skipSpace();
    if (i_ < s_.size() && s_[i_] == ',') {
      ++i_;
      skipSpace();
    }
  }
  [[nodiscard]] bool atEnd() {
    skipSpace();
    return i_ >= s_.size();
  }
  [[nodiscard]] char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  char take() { return s_[i_++]; }
  [[nodiscard]] bool atNumber() {
    skipSpace();
    const char c = peek();
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  // number ::= sign? (digits ('.' digits?)? | '.' digits) exponent?
  double number() {
    skipSpace();
    const std::size_t begin = i_;
    if (peek() == '+' || peek() == '-') ++i_;
    std::size_t digits = 0;
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_, ++digits;
    if (peek() == '.') {
      ++i_;
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_, ++digits;
    }
    if (digits == 0) {
      i_ = begin;
      fail("expected a number");
    }
    if (peek() == 'e' || peek() == 'E') {
      const std::size_t save = i_;
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      std::size_t expDigits = 0;
      while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_, ++expDigits;
      if (expDigits == 0) i_ = save;  // "1e" is the number 1 followed by something else
    }
    const std::string text(s_.substr(begin, i_ - begin));
    const double v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v)) {
      i_ = begin;
      fail("number out of range");
    }
    skipSeparator();
    return v;
  }
  // An arc flag: a single 0 or 1, which may be followed directly by the next number.
  bool flag() {
    skipSpace();
    const char c = peek();
    if (c != '0' && c != '1') fail("expected an arc flag (0 or 1)");
    ++i_;
    skipSeparator();
    return c == '1';
  }
  [[nodiscard]] std::size_t pos() const { return i_; }
  [[nodiscard]] std::string_view rest() const { return s_.substr(i_); }
  void advance(std::size_t n) { i_ += n; }

 private:
  std::string_view s_;
  std::string what_;
  const char* grammar_;
  std::size_t i_ = 0;
};

// Angle from u to v in (-pi, pi].
double angleBetween(const Vec2& u, const Vec2& v) {
  return std::atan2(cross2(u, v), glm::dot(u, v));
}

// SVG 1.1 F.6.5 (endpoint to centre) with F.6.6 (out-of-range radii), in the radii-normalized
// form (q.x / rx, q.y / ry): the textbook rx^2 ry^2 - ... overflows to inf - inf = NaN for
// radii past 1e154 (fuzz_svg_path: radii 5e31 and 5e302). Returns Line when the arc
// degenerates to one: a zero radius, or radii so large against the chord that the arc's
// sagitta is nothing (the small arc; the large one is then too far out to draw and is
// TooLarge). p0 == p3 is handled by the caller.
enum class ArcShape { Arc, Line, TooLarge };

ArcShape arcToCentre(const Vec2& p0, const Vec2& p3, double rx, double ry, double phiDeg,
                     bool largeArc, bool sweep, PathSegment& seg) {
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0 || ry == 0) return ArcShape::Line;
  const double phi = glm::radians(std::fmod(phiDeg, 360.0));
  const double cp = std::cos(phi), sp = std::sin(phi);
  const Vec2 h = 0.5 * (p0 - p3);
  const Vec2 q{cp * h.x + sp * h.y, -sp * h.x + cp * h.y};  // x1', y1'
  Vec2 n{q.x / rx, q.y / ry};
  const double lambda = n.x * n.x + n.y * n.y;
  if (lambda > 1) {
    const double s = std::sqrt(lambda);
    rx *= s;
    ry *= s;
    n /= s;
  }
  // coef^2 = (rx^2 ry^2 - rx^2 q.y^2 - ry^2 q.x^2) / (rx^2 q.y^2 + ry^2 q.x^2) = (1 - L) / L.
  const double l = std::min(lambda, 1.0);
  if (!(l > 1e-280)) return largeArc ? ArcShape::TooLarge : ArcShape::Line;
  double coef = std::sqrt(std::max(0.0, (1 - l) / l));
  if (largeArc == sweep) coef = -coef;
  const Vec2 cq{coef * rx * n.y, -coef * ry * n.x};
  const Vec2 mid = 0.5 * (p0 + p3);
  seg.kind = PathSegment::Kind::Arc;
  seg.p0 = p0;
  seg.p3 = p3;
  seg.centre = {cp * cq.x - sp * cq.y + mid.x, sp * cq.x + cp * cq.y + mid.y};
  seg.radii = {rx, ry};
  seg.phi = phi;
  // (q - cq) / r, (-q - cq) / r, with q / r = n.
  const Vec2 u{n.x - coef * n.y, n.y + coef * n.x};
  const Vec2 v{-n.x - coef * n.y, -n.y + coef * n.x};
  seg.theta0 = std::atan2(u.y, u.x);
  double dt = angleBetween(u, v);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  seg.dtheta = dt;
  const bool finite = std::isfinite(seg.centre.x) && std::isfinite(seg.centre.y) && std::isfinite(seg.radii.x) &&
                      std::isfinite(seg.radii.y) && std::isfinite(seg.theta0) && std::isfinite(seg.dtheta);
  if (!finite) return largeArc ? ArcShape::TooLarge : ArcShape::Line;
  return ArcShape::Arc;
}

bool isCommand(char c) { return std::string_view("MmLlHhVvCcSsQqTtAaZz").find(c) != std::string_view::npos; }

// Path data read one command at a time (SVG 1.1 §8.3), with the pen, the subpath being
// drawn and what S and T reflect (the previous command and its last control point).
class PathParser {
 public:
  PathParser(std::string_view d, const std::string& what) : sc_(d, what, "path data") {}

  std::vector<Subpath> run() {
    if (sc_.atEnd()) return out_;
    while (!sc_.atEnd()) {
      readCommand();
      const bool rel = std::islower(static_cast<unsigned char>(cmd_)) != 0;
      const char up = char(std::toupper(static_cast<unsigned char>(cmd_)));
      if (draw(up, rel)) {
        prev_ = up;
        lastCtrl_ = pen_;
      }
    }
    flush();
    return out_;
  }

 private:
  // The next command letter, or else an implicit repeat of the last one (after a moveto, a
  // lineto).
  void readCommand() {
    if (isCommand(sc_.peek())) {
      cmd_ = sc_.take();
    } else if (cmd_ == 0) {
      sc_.fail("path data must begin with a moveto (M or m)");
    } else if (!sc_.atNumber()) {
      sc_.fail(std::string("unexpected character '") + sc_.peek() + "'");
    } else if (cmd_ == 'Z' || cmd_ == 'z') {
      sc_.fail("numbers after Z (closepath takes none)");
    }
    if (prev_ == 0 && cmd_ != 'M' && cmd_ != 'm') sc_.fail("path data must begin with a moveto (M or m)");
  }

  // One command's numbers and what it draws; true where the caller then records it as the
  // previous command with no control point (S and T reflect the pen).
  bool draw(char up, bool rel) {
    const Vec2 base = rel ? pen_ : Vec2(0);
    switch (up) {
      case 'M': moveTo(point(base), rel); return false;
      case 'Z': closePath(); return false;
      case 'L': lineTo(point(base)); return true;
      case 'H': {
        const double x = sc_.number();
        lineTo({rel ? pen_.x + x : x, pen_.y});
        return true;
      }
      case 'V': {
        const double y = sc_.number();
        lineTo({pen_.x, rel ? pen_.y + y : y});
        return true;
      }
      case 'C':
      case 'S': cubic(up, base); return false;
      case 'Q':
      case 'T': quad(up, base); return false;
      case 'A': arc(base); return true;
      default: sc_.fail(std::string("unknown command '") + cmd_ + "'");
    }
  }

  Vec2 point(const Vec2& base) {
    const double x = sc_.number();
    const double y = sc_.number();
    return base + Vec2(x, y);
  }

  void flush() {
    if (open_ && !cur_.segments.empty()) out_.push_back(cur_);
    cur_ = Subpath{};
    open_ = false;
  }
  // A drawing command right after Z continues from the closed subpath's start.
  void add(const PathSegment& s) {
    if (!open_) {
      cur_ = Subpath{};
      cur_.start = pen_;
      open_ = true;
    }
    cur_.segments.push_back(s);
  }

  void moveTo(const Vec2& p, bool rel) {
    flush();
    cur_.start = p;
    open_ = true;
    pen_ = start_ = p;
    cmd_ = rel ? 'l' : 'L';  // numbers that follow are linetos
    lastCtrl_ = pen_;
    prev_ = 'M';
  }
  void closePath() {
    if (open_) {
      cur_.closed = true;
      out_.push_back(cur_);
      cur_ = Subpath{};
      open_ = false;
    }
    pen_ = start_;
    lastCtrl_ = pen_;
    prev_ = 'Z';
  }
  void lineTo(const Vec2& p) {
    add({PathSegment::Kind::Line, pen_, pen_, p, p});
    pen_ = p;
  }
  // C, or S with its first control point the reflection of the last one.
  void cubic(char up, const Vec2& base) {
    Vec2 c1;
    if (up == 'C') {
      c1 = point(base);
    } else {
      c1 = (prev_ == 'C' || prev_ == 'S') ? 2.0 * pen_ - lastCtrl_ : pen_;
    }
    const Vec2 c2 = point(base);
    const Vec2 p = point(base);
    add({PathSegment::Kind::Cubic, pen_, c1, c2, p});
    lastCtrl_ = c2;
    pen_ = p;
    prev_ = up;
  }
  // Q, or T with its control point the reflection of the last one.
  void quad(char up, const Vec2& base) {
    Vec2 c;
    if (up == 'Q')
      c = point(base);
    else
      c = (prev_ == 'Q' || prev_ == 'T') ? 2.0 * pen_ - lastCtrl_ : pen_;
    const Vec2 p = point(base);
    add({PathSegment::Kind::Quad, pen_, c, c, p});
    lastCtrl_ = c;
    pen_ = p;
    prev_ = up;
  }
  void arc(const Vec2& base) {
    const double rx = sc_.number();
    const double ry = sc_.number();
    const double rot = sc_.number();
    const bool large = sc_.flag();
    const bool sweep = sc_.flag();
    const Vec2 p = point(base);
    // Negative radii are taken as their absolute values (arcToCentre), as SVG says.
    if (p != pen_) {
      PathSegment s;
      switch (arcToCentre(pen_, p, rx, ry, rot, large, sweep, s)) {
        case ArcShape::Arc: add(s); break;
        case ArcShape::Line: add({PathSegment::Kind::Line, pen_, pen_, p, p}); break;
        case ArcShape::TooLarge:
          sc_.fail("the large arc's radii are too large for its endpoints (its centre lies beyond any number)");
      }
    }
    pen_ = p;
  }

  Scanner sc_;
  std::vector<Subpath> out_;
  Subpath cur_;
  bool open_ = false;            // cur_ has been started by a moveto
  Vec2 pen_{0}, start_{0};       // current point, start of the current subpath
  Vec2 lastCtrl_{0};             // last Bézier control point, for S and T
  char prev_ = 0;                // previous command (upper case)
  char cmd_ = 0;                 // the command being repeated
};

}  // namespace

std::vector<Subpath> parsePathData(std::string_view d, const std::string& what) { return PathParser(d, what).run(); }

Affine2 parseTransform(std::string_view s, const std::string& what) {
  Scanner sc(s, what, "transform");
  Affine2 total;
  while (!sc.atEnd()) {
    std::string name;
    while (std::isalpha(static_cast<unsigned char>(sc.peek()))) name += sc.take();
    if (name.empty()) sc.fail("expected matrix, translate, scale, rotate, skewX or skewY");
    sc.skipSpace();
    if (sc.peek() != '(') sc.fail("expected '(' after " + name);
    sc.take();
    std::vector<double> args;
    while (!sc.atEnd() && sc.peek() != ')') args.push_back(sc.number());
    if (sc.peek() != ')') sc.fail("missing ')' after " + name);
    sc.take();
    auto need = [&](std::size_t lo, std::size_t hi) {
      if (args.size() < lo || args.size() > hi)
        sc.fail(name + " takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
                " numbers, got " + std::to_string(args.size()));
    };
    Affine2 t;
    if (name == "matrix") {
      need(6, 6);
      t = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (name == "translate") {
      need(1, 2);
      t.e = args[0];
      t.f = args.size() > 1 ? args[1] : 0.0;
    } else if (name == "scale") {
      need(1, 2);
      t.a = args[0];
      t.d = args.size() > 1 ? args[1] : args[0];
    } else if (name == "rotate") {
      if (args.size() != 1 && args.size() != 3) sc.fail("rotate takes 1 or 3 numbers, got " + std::to_string(args.size()));
      const double r = glm::radians(args[0]);
      const Affine2 rot{std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
      if (args.size() == 3) {
        const Affine2 to{1, 0, 0, 1, args[1], args[2]}, back{1, 0, 0, 1, -args[1], -args[2]};
        t = to * rot * back;
      } else {
        t = rot;
      }
    } else if (name == "skewX") {
      need(1, 1);
      t.c = std::tan(glm::radians(args[0]));
    } else if (name == "skewY") {
      need(1, 1);
      t.b = std::tan(glm::radians(args[0]));
    } else {
      sc.fail("unknown transform '" + name + "'");
    }
    total = total * t;
    sc.skipSeparator();
  }
  return total;
}

std::vector<double> parseNumberList(std::string_view s, const std::string& what) {
  Scanner sc(s, what, "number list");
  std::vector<double> v;
  while (!sc.atEnd()) v.push_back(sc.number());
  return v;
}

}  // namespace jz::pattern
