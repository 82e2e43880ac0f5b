#pragma once
// Geodesic distance on a local patch by the heat method (Crane, Weischedel, Wardetzky,
// "Geodesics in Heat", ACM TOG 2013): integrate heat for a short time t = h^2 from the
// sources, normalize its gradient X = -grad u / |grad u|, and solve the Poisson problem
// L phi = div X. Both solves use Eigen's sparse Cholesky (SimplicialLDLT) on the cotan
// Laplacian of a patch only: the faces connected to the sources through faces within
// radius + margin (Euclidean) of them. Geodesic distance is never below the Euclidean one, so
// that patch holds every geodesic ball of radius <= radius and the shortest paths inside it;
// the cost grows with the region, not the mesh.
//
// Why region growth needs it: a Euclidean ball takes in whatever surface bends back
// within T of the anchor (the other side of a gap between fingers or legs); measured along the
// surface those faces are far.
#include <unordered_map>
#include <vector>

#include "surface/mesh.h"
#include "surface/surface_curve.h"

namespace jz::surface {

struct GeodesicOptions {
  /// t = timeFactor * h^2, h = mean edge length of the patch. Crane et al. use 1; on an
  /// icosphere of 82k faces the worst error at 0.2..1 radians was -1.3% with 1, -0.85% with 2
  /// (less direction noise in the normalized gradient), so 2.
  double timeFactor = 2.0;
  double margin = 0.25;     // patch radius = radius * (1 + margin) + 2 * longest patch edge
};

class LocalGeodesic {
 public:
  /// Distances from sources (points on mesh, all in one connected part; for a curve its dense
  /// samples, weighted by the arc length each one stands for), valid up to radius (model
  /// units). visited (if given) receives every face read. Throws jz::Error(SolverFailed) if a
  /// factorization fails (degenerate patch).
  LocalGeodesic(const Mesh& mesh, const std::vector<SurfacePoint>& sources, double radius,
                const GeodesicOptions& options = {}, std::vector<FaceId>* visited = nullptr);

  /// Distance of vertex v, or +infinity when v is outside the patch.
  [[nodiscard]] double vertexDistance(VertexId v) const;
  /// Lower bound of face f's distance (its closest point's) for region growth: 0 for a face
  /// that holds a source, else the least of its corners' distances minus its longest edge
  /// (+infinity outside the patch). Growth takes the larger of this and the Euclidean
  /// distance, also a lower bound: Euclidean where the surface is flat enough, far where the
  /// surface only comes back round a bend.
  [[nodiscard]] double faceDistance(FaceId f) const;
  /// The distance at a surface point (barycentric interpolation of its face's vertices).
  [[nodiscard]] double pointDistance(const SurfacePoint& p) const;
  [[nodiscard]] std::size_t patchFaces() const { return patchFaces_.size(); }
  [[nodiscard]] std::size_t patchVertices() const { return dist_.size(); }

 private:
  /// Throws for a system that cannot be factored: MeshDefect when the patch has a zero-area
  /// face, SolverFailed otherwise.
  [[noreturn]] void refuseDegenerate(const Mesh& mesh, const char* system) const;
  const Mesh* mesh_;
  std::vector<int> local_;  // vertex -> its index in dist_, -1 outside the patch
  std::vector<double> dist_;
  std::vector<FaceId> patchFaces_;
  std::unordered_map<FaceId, bool> sourceFace_;
};

}  // namespace jz::surface
