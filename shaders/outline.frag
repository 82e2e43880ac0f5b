#version 450
// Outline pass, fragment stage: the rim colour, and the ID of the face the rim belongs to
// (so a rim pixel still names a triangle of the mesh).
layout(location = 0) flat in uint vFace;
layout(location = 0) out vec4 outColor;
layout(location = 1) out uint outTriangleId;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 eye;
  vec4 light;
  uvec4 misc;
  uvec4 outline;
} pc;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
  outColor = vec4(srgbToLinear(unpackUnorm4x8(pc.outline.w).rgb), 1.0);
  outTriangleId = pc.misc.x + vFace;
}
