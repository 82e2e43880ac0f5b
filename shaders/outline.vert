#version 450
// Outline pass, vertex stage: each rim edge (an edge of one face only: where the surface
// ends, render/gpu_mesh.h) is one instance of six vertices, a screen-space quad of the
// outline's width around the projected edge, extended by half the width at both ends so
// consecutive edges join without gaps. No wideLines feature needed. The edge is pulled a
// little towards the eye along its view ray (screen position unchanged) so it wins the depth
// test against its own faces but stays hidden behind the rest of the model.
layout(location = 0) in vec3 inA;
layout(location = 1) in vec3 inB;
layout(location = 2) in uint inFace;
layout(location = 0) flat out uint vFace;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 eye;
  vec4 light;
  uvec4 misc;
  uvec4 outline;  // x, y: viewport px; z: width px (float bits); w: colour RGBA8 (sRGB)
} pc;

const float kPull = 0.003;  // share of the distance to the eye

void main() {
  // (end, side) per vertex of the two triangles of the quad.
  const vec2 corners[6] = vec2[](vec2(0, -1), vec2(1, -1), vec2(1, 1),
                                 vec2(0, -1), vec2(1, 1), vec2(0, 1));
  const vec2 c = corners[gl_VertexIndex % 6];
  const vec3 a = inA + (pc.eye.xyz - inA) * kPull;
  const vec3 b = inB + (pc.eye.xyz - inB) * kPull;
  const vec4 ca = pc.mvp * vec4(a, 1.0);
  const vec4 cb = pc.mvp * vec4(b, 1.0);
  vFace = inFace;
  if (ca.w <= 0.0 || cb.w <= 0.0) {  // an end behind the eye: drop the edge
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  const vec2 halfViewport = 0.5 * vec2(pc.outline.xy);
  const vec2 sa = ca.xy / ca.w * halfViewport;
  const vec2 sb = cb.xy / cb.w * halfViewport;
  vec2 dir = sb - sa;
  const float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  const vec2 across = vec2(-dir.y, dir.x);
  const float halfWidth = 0.5 * uintBitsToFloat(pc.outline.z);
  vec4 p = c.x < 0.5 ? ca : cb;
  const vec2 offsetPx = halfWidth * (c.y * across + (2.0 * c.x - 1.0) * dir);
  p.xy += offsetPx / halfViewport * p.w;
  gl_Position = p;
}
