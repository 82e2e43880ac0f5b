#include "io/cut_svg.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/error.h"
#include "io/atomic_file.h"

namespace jz::io {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", std::abs(v) < 5e-5 ? 0.0 : v);
  return buf;
}

}  // namespace

std::vector<std::vector<Vec2>> chartBorderLoops(const param::Chart& chart) {
  const auto edges = chart.borderEdges();
  std::map<int, std::vector<int>> next;
  for (const auto& [a, b] : edges) {
    next[a].push_back(b);
    next[b].push_back(a);
  }
  std::set<std::pair<int, int>> used;
  auto take = [&](int a, int b) { return used.insert({std::min(a, b), std::max(a, b)}).second; };
  std::vector<std::vector<Vec2>> loops;
  for (const auto& [a0, b0] : edges) {
    if (!take(a0, b0)) continue;
    std::vector<int> loop{a0, b0};
    int prev = a0, cur = b0;
    while (cur != a0) {
      int step = -1;
      for (int n : next[cur])
        if (n != prev && take(cur, n)) {
          step = n;
          break;
        }
      if (step < 0) break;  // an open chain (pinched border): drawn as far as it goes
      prev = cur;
      cur = step;
      if (cur != a0) loop.push_back(cur);
    }
    std::vector<Vec2> pts;
    for (int v : loop) pts.push_back(chart.uv[std::size_t(v)]);
    loops.push_back(std::move(pts));
  }
  return loops;
}

std::string cutSvg(const geom2::PolygonSet& cut, const std::vector<std::vector<Vec2>>& score,
                   const CutSvgOptions& o) {
  if (!(o.mmPerUnit > 0) || !std::isfinite(o.mmPerUnit))
    throw Error(ErrorCode::InvalidArgument, "cut file scale must be > 0 mm per model unit");
  geom2::Box2 box;
  for (const auto& poly : cut) {
    for (const Vec2& p : poly.outer) box.extend(p);
    for (const auto& h : poly.holes)
      for (const Vec2& p : h) box.extend(p);
  }
  for (const auto& line : score)
    for (const Vec2& p : line) box.extend(p);
  if (box.empty()) throw Error(ErrorCode::InvalidArgument, "cut file: nothing to draw");
  const double w = (box.hi.x - box.lo.x) * o.mmPerUnit + 2 * o.marginMm;
  const double h = (box.hi.y - box.lo.y) * o.mmPerUnit + 2 * o.marginMm;
  // Millimetres, y down: x' = margin + s (x - lo.x), y' = margin + s (hi.y - y).
  auto pt = [&](const Vec2& p) {
    return num(o.marginMm + o.mmPerUnit * (p.x - box.lo.x)) + "," +
           num(o.marginMm + o.mmPerUnit * (box.hi.y - p.y));
  };
  auto path = [&](const std::vector<Vec2>& loop) {
    std::string d;
    for (std::size_t i = 0; i < loop.size(); ++i) d += (i ? " L" : "M") + pt(loop[i]);
    return d + " Z";
  };
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"" + num(w) +
       "mm\" height=\"" + num(h) + "mm\" viewBox=\"0 0 " + num(w) + " " + num(h) + "\">\n";
  s += "  <!-- jianzhi cut file: 1 model unit = " + num(o.mmPerUnit) + " mm -->\n";
  const std::string style = "fill=\"none\" stroke-width=\"" + num(o.strokeMm) +
                            "\" stroke-linejoin=\"round\"";
  s += "  <g id=\"score\" inkscape:groupmode=\"layer\" inkscape:label=\"score\">\n";
  for (const auto& line : score)
    if (line.size() >= 2) s += "    <path d=\"" + path(line) + "\" stroke=\"#0000ff\" " + style + "/>\n";
  s += "  </g>\n";
  s += "  <g id=\"cut\" inkscape:groupmode=\"layer\" inkscape:label=\"cut\">\n";
  for (const auto& poly : cut) {
    s += "    <path d=\"" + path(poly.outer) + "\" stroke=\"#ff0000\" " + style + "/>\n";
    for (const auto& hole : poly.holes)
      s += "    <path d=\"" + path(hole) + "\" stroke=\"#ff0000\" " + style + "/>\n";
  }
  s += "  </g>\n</svg>\n";
  return s;
}

void writeCutSvg(const std::filesystem::path& path, const geom2::PolygonSet& cut,
                 const std::vector<std::vector<Vec2>>& score, const CutSvgOptions& options) {
  writeTextAtomically(path, cutSvg(cut, score, options));
}

}  // namespace jz::io
