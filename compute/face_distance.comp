#version 450
// Exact distance from one point to every triangle: GPU twin of surface/face_distance.cpp.
// Closest point by the Voronoi-region walk of Ericson, Real-Time Collision Detection §5.1.5,
// branch for branch the same as surface/triangle_geometry.cpp (there in double, here float).
layout(local_size_x = 256) in;

// Three vec4 per triangle (xyz = corner, relative to the mesh centre; w unused).
layout(std430, set = 0, binding = 0) readonly buffer Corners { vec4 corners[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Distances { float distances[]; };

layout(push_constant) uniform Push {
  vec4 point;  // xyz: query point relative to the mesh centre
  uint triangleCount;
} pc;

vec3 closestPointOnTriangle(vec3 p, vec3 a, vec3 b, vec3 c) {
  const vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const vec3 bp = p - b;
  const float d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const vec3 cp = p - c;
  const float d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const float sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // degenerate triangle: fall back to a vertex
  const float denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

void main() {
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint f = gl_GlobalInvocationID.x; f < pc.triangleCount; f += stride) {
    const vec3 a = corners[3 * f].xyz, b = corners[3 * f + 1].xyz, c = corners[3 * f + 2].xyz;
    distances[f] = length(pc.point.xyz - closestPointOnTriangle(pc.point.xyz, a, b, c));
  }
}
