#version 450
// Distance from every triangle to a polyline (a strip's central line): GPU twin of
// surface/curve_distance.cpp. Segment-triangle distance as surface/segment_triangle_distance.cpp:
// 0 when the segment pierces the triangle (Moller-Trumbore), else the least of the segment's
// ends against the triangle (Ericson §5.1.5) and the triangle's edges against the segment
// (Ericson §5.1.9); there in double, here float.
layout(local_size_x = 256) in;

layout(std430, set = 0, binding = 0) readonly buffer Corners { vec4 corners[]; };
layout(std430, set = 0, binding = 1) readonly buffer Points { vec4 points[]; };  // xyz, centred
layout(std430, set = 0, binding = 2) writeonly buffer Distances { float distances[]; };

layout(push_constant) uniform Push {
  uint triangleCount;
  uint pointCount;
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
  if (!(sum > 0.0)) return a;
  const float denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

float segmentSegment(vec3 p0, vec3 p1, vec3 q0, vec3 q1) {
  const vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const float a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  float s = 0.0, t = 0.0;
  if (a <= 1e-30 && e <= 1e-30) return length(r);
  if (a <= 1e-30) {
    t = clamp(f / e, 0.0, 1.0);
  } else {
    const float c = dot(d1, r);
    if (e <= 1e-30) {
      s = clamp(-c / a, 0.0, 1.0);
    } else {
      const float b = dot(d1, d2), denom = a * e - b * b;
      s = denom > 0.0 ? clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return length((p0 + s * d1) - (q0 + t * d2));
}

bool pierces(vec3 p0, vec3 p1, vec3 a, vec3 b, vec3 c) {
  const vec3 d = p1 - p0;
  const float len = length(d);
  if (!(len > 0.0)) return false;
  const vec3 dir = d / len, e1 = b - a, e2 = c - a, pv = cross(dir, e2);
  const float det = dot(e1, pv);
  if (abs(det) <= 1e-7 * length(e1) * length(e2)) return false;
  const float inv = 1.0 / det;
  const vec3 tv = p0 - a;
  const float u = dot(tv, pv) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const vec3 qv = cross(tv, e1);
  const float v = dot(dir, qv) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const float t = dot(e2, qv) * inv;
  return t > 0.0 && t <= len;
}

float segmentTriangle(vec3 p0, vec3 p1, vec3 a, vec3 b, vec3 c) {
  if (pierces(p0, p1, a, b, c)) return 0.0;
  float best = min(length(p0 - closestPointOnTriangle(p0, a, b, c)),
                   length(p1 - closestPointOnTriangle(p1, a, b, c)));
  best = min(best, segmentSegment(p0, p1, a, b));
  best = min(best, segmentSegment(p0, p1, b, c));
  best = min(best, segmentSegment(p0, p1, c, a));
  return best;
}

void main() {
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint f = gl_GlobalInvocationID.x; f < pc.triangleCount; f += stride) {
    const vec3 a = corners[3 * f].xyz, b = corners[3 * f + 1].xyz, c = corners[3 * f + 2].xyz;
    float best = 3.0e38;
    if (pc.pointCount == 1u) best = length(points[0].xyz - closestPointOnTriangle(points[0].xyz, a, b, c));
    for (uint s = 0u; s + 1u < pc.pointCount; ++s)
      best = min(best, segmentTriangle(points[s].xyz, points[s + 1u].xyz, a, b, c));
    distances[f] = best;
  }
}
