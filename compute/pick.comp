#version 450
// Nearest ray/triangle hit over all triangles: GPU twin of surface/ray_pick.cpp.
// Möller–Trumbore, both sides, float. Each invocation walks a grid-stride slice of the
// triangles keeping its nearest (t, id); the workgroup reduces in shared memory and writes one
// candidate; the host reduces the few candidates (gpu_picker.cpp says why).
// Order everywhere: smaller t first, equal t -> smaller triangle id.
layout(local_size_x = 256) in;

// Three vec4 per triangle (xyz = corner, relative to the mesh centre; w unused).
layout(std430, set = 0, binding = 0) readonly buffer Corners { vec4 corners[]; };
// One (floatBitsToUint(t), id) per workgroup; (+inf, 0xFFFFFFFF) when nothing was hit.
layout(std430, set = 0, binding = 1) writeonly buffer Candidates { uvec2 candidates[]; };

layout(push_constant) uniform Push {
  vec4 origin;     // xyz: ray origin relative to the mesh centre
  vec4 direction;  // xyz: unit direction
  uint triangleCount;
} pc;

const uint kNone = 0xFFFFFFFFu;
shared float sT[256];
shared uint sId[256];

bool closer(float ta, uint ia, float tb, uint ib) { return ta < tb || (ta == tb && ia < ib); }

void main() {
  const float inf = uintBitsToFloat(0x7F800000u);
  float bestT = inf;
  uint bestId = kNone;
  const vec3 o = pc.origin.xyz, d = pc.direction.xyz;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint f = gl_GlobalInvocationID.x; f < pc.triangleCount; f += stride) {
    const vec3 a = corners[3 * f].xyz, b = corners[3 * f + 1].xyz, c = corners[3 * f + 2].xyz;
    const vec3 e1 = b - a, e2 = c - a;
    const vec3 pv = cross(d, e2);
    const float det = dot(e1, pv);
    // Same rule as the CPU: reject only (nearly) parallel or degenerate triangles.
    if (abs(det) <= 1e-14 * length(e1) * length(e2)) continue;
    const float inv = 1.0 / det;
    const vec3 tv = o - a;
    const float u = dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const vec3 qv = cross(tv, e1);
    const float v = dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const float t = dot(e2, qv) * inv;
    if (t <= 0.0) continue;
    if (t < bestT) {  // f increases per invocation: ties keep the smaller id
      bestT = t;
      bestId = f;
    }
  }

  const uint lid = gl_LocalInvocationID.x;
  sT[lid] = bestT;
  sId[lid] = bestId;
  barrier();
  for (uint span = gl_WorkGroupSize.x / 2; span > 0; span >>= 1) {
    if (lid < span && closer(sT[lid + span], sId[lid + span], sT[lid], sId[lid])) {
      sT[lid] = sT[lid + span];
      sId[lid] = sId[lid + span];
    }
    barrier();
  }
  if (lid == 0) candidates[gl_WorkGroupID.x] = uvec2(floatBitsToUint(sT[0]), sId[0]);
}
