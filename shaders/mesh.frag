#version 450
// Mesh pass, fragment stage: two-sided paper shading and the triangle ID.
// Smooth (flag 1): the interpolated vertex normal. Flat: the per-face normal from screen-space
// derivatives of the interpolated position (a finite difference of a plane lies in the plane,
// so it is the face normal, also at triangle edges). Either is turned towards the eye; front
// and back faces get different paper colours. Unlit (flag 2): the front colour as it is, for
// the projected 2D paper-cut. Flag 4: back faces are discarded, so holes show the background.
// gl_PrimitiveID needs the geometryShader feature (gpu/context.h) and restarts at 0 per draw,
// hence the base offset.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec4 outColor;      // linear; the sRGB attachment encodes it
layout(location = 1) out uint outTriangleId;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 eye;    // xyz: eye, mesh coordinates
  vec4 light;  // xyz: unit direction towards the light; w: ambient
  uvec4 misc;  // x: base triangle id; y: front, z: back colour (sRGB RGBA8); w: flags
  uvec4 outline;  // x, y: viewport px; z: width (float bits); w: colour (outline.frag)
} pc;

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
  const uint flags = pc.misc.w;
  if (!gl_FrontFacing && (flags & 4u) != 0u) discard;
  outTriangleId = pc.misc.x + uint(gl_PrimitiveID);
  const vec3 base = srgbToLinear(unpackUnorm4x8(gl_FrontFacing ? pc.misc.y : pc.misc.z).rgb);
  if ((flags & 2u) != 0u) {
    outColor = vec4(base, 1.0);
    return;
  }
  const vec3 toEye = normalize(pc.eye.xyz - vPosition);
  vec3 n;
  if ((flags & 1u) != 0u) {
    const float len = length(vNormal);
    n = len > 0.0 ? vNormal / len : toEye;
    if (!gl_FrontFacing) n = -n;  // the inside of the paper faces the other way
  } else {
    n = cross(dFdx(vPosition), dFdy(vPosition));
    const float len = length(n);
    n = len > 0.0 ? n / len : toEye;  // sliver seen edge-on: light it as if facing us
    if (dot(n, toEye) < 0.0) n = -n;
  }
  const float ambient = pc.light.w;
  const float diffuse = max(dot(n, pc.light.xyz), 0.0);
  outColor = vec4(base * (ambient + (1.0 - ambient) * diffuse), 1.0);
}
