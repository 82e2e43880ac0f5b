#include "param/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "geom2/predicates.h"

namespace jz::param {

Chart Chart::fromFaces(const surface::Mesh& mesh, const std::vector<surface::FaceId>& faces) {
  Chart c;
  c.faces = faces;
  c.triangles.reserve(faces.size());
  c.vertices.reserve(faces.size() / 2 + 16);  // a disk: about half as many vertices as faces
  // Local indices by first appearance through an open-addressing table (three lookups per
  // face, most of them finding a vertex already numbered).
  std::size_t capacity = 64;
  while (capacity < 2 * faces.size() + 8) capacity *= 2;
  const std::size_t mask = capacity - 1;
  std::vector<std::pair<surface::VertexId, int>> table(capacity, {surface::kInvalid, -1});
  for (surface::FaceId f : faces) {
    std::array<int, 3> t{};
    const auto fv = mesh.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      std::size_t i = std::size_t((std::uint64_t(std::uint32_t(fv[k])) * 0x9E3779B97F4A7C15ull) >> 32) & mask;
      while (table[i].first != surface::kInvalid && table[i].first != fv[k]) i = (i + 1) & mask;
      if (table[i].first == surface::kInvalid) {
        table[i] = {fv[k], int(c.vertices.size())};
        c.vertices.push_back(fv[k]);
      }
      t[k] = table[i].second;
    }
    c.triangles.push_back(t);
  }
  c.positions.reserve(c.vertices.size());
  for (surface::VertexId v : c.vertices) c.positions.push_back(mesh.position(v));
  return c;
}

int Chart::localIndex(surface::VertexId v) const {
  const auto it = std::find(vertices.begin(), vertices.end(), v);
  return it == vertices.end() ? -1 : int(it - vertices.begin());
}

double Chart::signedArea(std::size_t i) const {
  const auto& t = triangles[i];
  return 0.5 * cross2(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
}

std::size_t Chart::flippedCount() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (!(signedArea(i) > 0)) ++n;
  return n;
}

std::vector<std::pair<int, int>> Chart::borderEdges() const {
  // Count the undirected edges in an open-addressing table, then sort only those that occur
  // once (this runs several times per placement, on charts of up to a few 100k triangles).
  std::size_t capacity = 64;
  while (capacity < 4 * triangles.size()) capacity *= 2;
  const std::size_t mask = capacity - 1;
  constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  std::vector<std::uint64_t> keys(capacity, kEmpty);
  std::vector<std::uint32_t> counts(capacity, 0);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
      std::size_t i = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
      while (keys[i] != kEmpty && keys[i] != key) i = (i + 1) & mask;
      keys[i] = key;
      ++counts[i];
    }
  std::vector<std::uint64_t> once;
  for (std::size_t i = 0; i < capacity; ++i)
    if (counts[i] == 1) once.push_back(keys[i]);
  std::sort(once.begin(), once.end());
  std::vector<std::pair<int, int>> border;
  border.reserve(once.size());
  for (const std::uint64_t key : once) border.emplace_back(int(key >> 32), int(key & 0xffffffffu));
  return border;
}

std::size_t Chart::borderCrossings() const { return borderCrossings(borderEdges()); }

std::size_t Chart::borderCrossings(const std::vector<std::pair<int, int>>& border) const {
  // Sweep in x: only edges whose x-ranges overlap are compared. Each edge's x-range is read
  // once into the array that is sorted (ARAP's line search asks at every step), and pairs
  // whose y-ranges are apart are skipped before the exact test.
  struct Span {
    double lo, hi, loY, hiY;
    int a, b;
  };
  std::vector<Span> spans;
  spans.reserve(border.size());
  for (const auto& [a, b] : border)
    spans.push_back({std::min(uv[a].x, uv[b].x), std::max(uv[a].x, uv[b].x), std::min(uv[a].y, uv[b].y),
                     std::max(uv[a].y, uv[b].y), a, b});
  std::sort(spans.begin(), spans.end(), [](const Span& s, const Span& t) { return s.lo < t.lo; });
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const Span& e = spans[i];
    for (std::size_t j = i + 1; j < spans.size() && spans[j].lo <= e.hi; ++j) {
      const Span& f = spans[j];
      if (f.loY > e.hiY || e.loY > f.hiY) continue;
      if (e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b) continue;  // adjacent along the border
      if (geom2::segmentsIntersect(uv[e.a], uv[e.b], uv[f.a], uv[f.b])) ++crossings;
    }
  }
  return crossings;
}

namespace {

// The angle sum at a vertex without an atan2 per corner (ARAP's line search asks at every
// step, so three atan2 per triangle would weigh): each corner turns the
// vertex's running direction z by its angle, a complex product; the turn count goes up
// when z enters the upper half-plane from below, which with turns of at most pi/2 (a
// corner over pi/2 turns by i first, exactly) happens only by crossing a full turn. The
// sum is 2 pi turns + arg z; one atan2 per vertex that has turned once settles it.
// One division per corner: z is not normalized after each turn, since a turn w has
// max(|w.x|, w.y) = 1 and |z| only grows, by at most sqrt(2) per corner; a power of two,
// which leaves its angle exact, brings it back long before it could overflow.
struct Turning {
  Vec2 z{1, 0};
  int turns = 0;
};

void turnBy(Turning& r, Vec2 w) {  // w: a turn in [0, pi/2], max(|w.x|, w.y) = 1
  const bool below = r.z.y < 0;
  Vec2 z(r.z.x * w.x - r.z.y * w.y, r.z.x * w.y + r.z.y * w.x);
  if (std::max(std::abs(z.x), std::abs(z.y)) > 0x1p256) z *= 0x1p-256;
  if (below && z.y >= 0) ++r.turns;
  r.z = z;
}

// Turns r by the angle of corner k of triangle t.
void turnCorner(Turning& r, const std::vector<Vec2>& uv, const std::array<int, 3>& t, int k) {
  const Vec2 a = uv[std::size_t(t[(k + 1) % 3])] - uv[std::size_t(t[k])],
             b = uv[std::size_t(t[(k + 2) % 3])] - uv[std::size_t(t[k])];
  Vec2 w(glm::dot(a, b), std::abs(cross2(a, b)));  // the corner's angle, in [0, pi]
  const double m = std::max(std::abs(w.x), w.y);
  if (!(m > 0) || !std::isfinite(m)) return;  // a degenerate corner turns by nothing
  w *= 1 / m;
  if (w.x < 0) {  // over pi/2: a quarter turn (exact), then the rest
    turnBy(r, Vec2(0, 1));
    w = Vec2(w.y, -w.x);
  }
  turnBy(r, w);
}

// Whether the turning of a vertex went past a full turn.
bool pastAFullTurn(const Turning& r) {
  if (r.turns == 0) return false;
  const double y = r.z.y + 0.0;  // -0 counts as the upper half-plane above, so as +0 here
  const double rest = y < 0 ? 2 * kPi + std::atan2(y, r.z.x) : std::atan2(y, r.z.x);
  return r.turns > 1 || rest > 1e-6;
}

}  // namespace

std::size_t Chart::branchVertices() const {
  std::vector<Turning> at(uv.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) turnCorner(at[std::size_t(t[k])], uv, t, k);
  std::size_t n = 0;
  for (const Turning& r : at) n += pastAFullTurn(r);
  return n;
}

Chart::VertexCorners Chart::cornersOf(const std::vector<char>& of) const {
  std::vector<int> slot(of.size(), -1);
  int count = 0;
  for (std::size_t v = 0; v < of.size(); ++v)
    if (of[v]) slot[v] = count++;
  VertexCorners out;
  out.offsets.assign(std::size_t(count) + 1, 0);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      if (const int s = slot[std::size_t(t[k])]; s >= 0) ++out.offsets[std::size_t(s) + 1];
  for (std::size_t i = 1; i < out.offsets.size(); ++i) out.offsets[i] += out.offsets[i - 1];
  out.corners.resize(std::size_t(out.offsets.back()));
  std::vector<int> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (const int s = slot[std::size_t(triangles[i][std::size_t(k)])]; s >= 0)
        out.corners[std::size_t(fill[std::size_t(s)]++)] = int(3 * i) + k;
  return out;
}

std::size_t Chart::branchVertices(const VertexCorners& among) const {
  std::size_t n = 0;
  for (std::size_t v = 0; v + 1 < among.offsets.size(); ++v) {
    Turning r;
    for (int i = among.offsets[v]; i < among.offsets[v + 1]; ++i) {
      const int c = among.corners[std::size_t(i)];
      turnCorner(r, uv, triangles[std::size_t(c / 3)], c % 3);
    }
    n += pastAFullTurn(r);
  }
  return n;
}

Vec2 Chart::pointAt(std::size_t i, const Vec3& b) const {
  const auto& t = triangles[i];
  return b.x * uv[t[0]] + b.y * uv[t[1]] + b.z * uv[t[2]];
}

}  // namespace jz::param
