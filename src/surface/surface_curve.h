#pragma once
// Curves on the surface (paper §4.2): the central line of a strip or the boundary of a drawn
// region. The user's few points are interpolated by a spline and sampled densely; every sample
// lies on the mesh (face + barycentric), and consecutive samples lie in the same face or in two
// faces that share an edge, so the curve is a connected chain of faces (what the boundary
// flood fill and the strip need).
//
// Two ways in, one representation out:
//  - points given as pixels: the spline is drawn in screen space (where the user drew it),
//    resampled there and reverse-projected through the depth buffer (render/stroke_resolver.h);
//  - points given on the surface (face + barycentric): a chord-length natural cubic spline
//    through their 3D positions, each sample projected onto the nearest surface point found by
//    a local search from the previous sample (sampleSurfaceCurve below).
// Either way the dense 3D samples are then located on the mesh by locatePolyline, which also
// works on a mesh that earlier placements have cut (ids differ, positions do not).
#include <vector>

#include "core/math.h"
#include "surface/mesh.h"

namespace jz::surface {

struct SurfacePoint {
  FaceId face = kInvalid;
  Vec3 bary{1.0 / 3.0};
  Vec3 position{0};
};

struct SurfaceCurve {
  std::vector<SurfacePoint> samples;  // dense; consecutive ones in the same or adjacent faces
  bool closed = false;                // the last sample connects back to the first
  /// Arc length up to each sample (3D polyline length), same size as samples.
  std::vector<double> arcLength;
  [[nodiscard]] double length() const;  // includes the closing segment when closed
  /// The point at arc length s in [0, length()] (linear between samples; its face is the
  /// face of the nearer sample, its barycentric coordinates those of the nearer sample).
  [[nodiscard]] std::size_t sampleAt(double s) const;
};

/// Faces that share an edge (kInvalid if none): the edge's vertices, else {-1, -1}.
std::array<VertexId, 2> sharedEdge(const Mesh& mesh, FaceId a, FaceId b);

/// The surface point nearest to p among the faces connected to start through faces that come
/// within radius of p (start always counts). visited (if given) receives every face read.
/// Cost: the faces of that ball.
SurfacePoint locateNear(const Mesh& mesh, FaceId start, const Vec3& p, double radius,
                        std::vector<FaceId>* visited = nullptr);

struct CurveOptions {
  /// Sample spacing along the spline, model units; 0 = a quarter of the mean edge length of
  /// the faces holding the control points.
  double spacing = 0;
  /// A spline point farther than this from the surface means the curve leaves the model
  /// between two of the user's points; 0 = 0.25 * the distance between those two points.
  double maxOffSurface = 0;
};

/// Spline through control points on the surface (face + bary), densely sampled and projected
/// onto the mesh. Throws jz::Error(InvalidArgument) naming the point index ("curve point 3")
/// when a point is not on the mesh, two consecutive points coincide, or the curve between
/// points i and i+1 leaves the surface. closed: the spline also runs from the last point back
/// to the first (needs >= 3 points); open needs >= 2.
SurfaceCurve sampleSurfaceCurve(const Mesh& mesh, const std::vector<SurfacePoint>& controls,
                                bool closed, const CurveOptions& options = {},
                                std::vector<FaceId>* visited = nullptr);

/// Locates dense 3D samples (e.g. a resolved stroke, on this or an earlier version of the mesh)
/// on mesh: the first one by a search from start, each next one near the previous, then
/// inserts located midpoints until consecutive samples share a face or an edge. Throws
/// jz::Error(PatternDoesNotFit) when a sample is not on the surface within tolerance (it lies
/// in a hole cut by an earlier placement) or two consecutive ones cannot be joined (the curve
/// jumps across a gap), naming the sample index.
SurfaceCurve locatePolyline(const Mesh& mesh, FaceId start, const std::vector<Vec3>& points,
                            bool closed, double tolerance, std::vector<FaceId>* visited = nullptr);

/// 3D positions of the samples.
std::vector<Vec3> curvePositions(const SurfaceCurve& c);

/// Chord-length natural cubic spline through 3D points (2 points: the segment), sampled
/// uniformly in parameter with at most spacing between samples. closed: the curve returns to
/// points[0] with matching tangent (the spline runs over the points padded periodically).
std::vector<Vec3> sampleSpline3(const std::vector<Vec3>& points, bool closed, double spacing,
                                std::vector<std::size_t>* controlSample = nullptr);

}  // namespace jz::surface
