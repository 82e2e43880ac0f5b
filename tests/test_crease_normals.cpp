// Smooth normals with a crease angle (surface/crease_normals.h) and boundary edges
// (surface/boundary_edges.h): a cube keeps its edges sharp, a sphere is smooth everywhere,
// triangles keep their order, rims are found where the surface ends.
#include <gtest/gtest.h>

#include <cmath>

#include "annulus.h"
#include "core/error.h"
#include "soup_meshes.h"
#include "surface/boundary_edges.h"
#include "surface/crease_normals.h"

using namespace jz;

namespace {

TriangleSoup cube() {
  TriangleSoup s;
  for (int i = 0; i < 8; ++i) s.positions.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  // Two triangles per side, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.emplace_back(q[0], q[1], q[2]);
    s.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return s;
}

glm::vec3 faceNormal(const TriangleSoup& s, std::size_t f) {
  const auto& t = s.triangles[f];
  return glm::normalize(glm::cross(s.positions[t[1]] - s.positions[t[0]], s.positions[t[2]] - s.positions[t[0]]));
}

// The split soup draws the same triangles: every corner keeps its position.
void expectSameTriangles(const TriangleSoup& in, const surface::CreaseNormals& out) {
  ASSERT_EQ(out.soup.triangles.size(), in.triangles.size());
  ASSERT_EQ(out.normals.size(), out.soup.positions.size());
  for (std::size_t f = 0; f < in.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(out.soup.positions[out.soup.triangles[f][k]], in.positions[in.triangles[f][k]]);
      EXPECT_EQ(out.sourceVertex[out.soup.triangles[f][k]], in.triangles[f][k]);
    }
  for (const glm::vec3& n : out.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(CreaseNormals, CubeEdgesStaySharpAtFortyDegrees) {
  const TriangleSoup c = cube();
  const auto out = surface::creaseNormals(c, 40.0);
  expectSameTriangles(c, out);
  EXPECT_EQ(out.soup.positions.size(), 24u);  // each corner once per side it touches
  for (std::size_t f = 0; f < c.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(glm::dot(out.normals[out.soup.triangles[f][k]], faceNormal(c, f)), 1.0f, 1e-6f);
}

TEST(CreaseNormals, CubeIsRoundedWhenTheCreaseExceedsNinetyDegrees) {
  const TriangleSoup c = cube();
  const auto out = surface::creaseNormals(c, 91.0);
  expectSameTriangles(c, out);
  EXPECT_EQ(out.soup.positions.size(), 8u);
  // Angle weighting: every side contributes pi/2 at a corner, so the normal is the diagonal.
  for (std::size_t v = 0; v < 8; ++v)
    EXPECT_NEAR(glm::dot(out.normals[v], glm::normalize(out.soup.positions[v])), 1.0f, 1e-6f);
}

TEST(CreaseNormals, SphereIsSmoothAndNormalsPointOutwards) {
  const TriangleSoup s = test::icosphere(8);
  const auto out = surface::creaseNormals(s, 40.0);
  expectSameTriangles(s, out);
  EXPECT_EQ(out.soup.positions.size(), s.positions.size());  // nothing split
  double worst = 1;
  for (std::size_t v = 0; v < out.normals.size(); ++v)
    worst = std::min(worst, double(glm::dot(out.normals[v], glm::normalize(out.soup.positions[v]))));
  EXPECT_GT(worst, std::cos(1.0 * std::numbers::pi / 180));  // within 1 degree of the radius
  // Crease 0 on the same sphere: every face is flat, so no corner is shared.
  const auto flat = surface::creaseNormals(s, 0.0);
  EXPECT_EQ(flat.soup.positions.size(), 3 * s.triangles.size());
}

TEST(CreaseNormals, FlippedAndDegenerateFacesNeverJoinAndNormalsStayUnit) {
  TriangleSoup s = test::icosphere(2);
  std::swap(s.triangles[0][1], s.triangles[0][2]);  // one face with the wrong orientation
  s.triangles.emplace_back(s.triangles[5][0], s.triangles[5][0], s.triangles[5][1]);  // no area
  const auto out = surface::creaseNormals(s, 60.0);
  expectSameTriangles(s, out);
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = out.soup.triangles[0][k];
    // No other face uses the flipped face's corners.
    for (std::size_t f = 1; f < out.soup.triangles.size(); ++f)
      for (int j = 0; j < 3; ++j) EXPECT_NE(out.soup.triangles[f][j], v);
  }
  EXPECT_THROW(surface::creaseNormals(s, -1.0), Error);
  EXPECT_THROW(surface::creaseNormals(s, 181.0), Error);
  s.triangles.emplace_back(0, 1, 9999);
  EXPECT_THROW(surface::creaseNormals(s, 40.0), Error);
}

TEST(BoundaryEdges, AnnulusRimsAndClosedSphere) {
  const TriangleSoup a = test::annulus(0.3, 1.0, 48, 4);
  const auto rims = surface::boundaryEdges(a);
  ASSERT_EQ(rims.size(), 2u * 48u);  // the hole's rim and the outer border
  int inner = 0;
  for (const auto& e : rims) {
    const double ra = glm::length(a.positions[e.a]), rb = glm::length(a.positions[e.b]);
    EXPECT_NEAR(ra, rb, 1e-6);
    inner += ra < 0.5;
    // The edge belongs to its face, in the face's direction.
    const auto& t = a.triangles[e.face];
    bool found = false;
    for (int k = 0; k < 3; ++k) found |= t[k] == e.a && t[(k + 1) % 3] == e.b;
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(inner, 48);
  EXPECT_TRUE(surface::boundaryEdges(test::icosphere(3)).empty());
}

}  // namespace
