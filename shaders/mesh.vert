#version 450
// Mesh pass, vertex stage: positions relative to the mesh centre (render/gpu_mesh.h) and,
// for smooth shading, vertex normals (crease-split at upload; binding 1 holds the positions
// again when a caller draws without normals, and the flags then say flat).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec3 vPosition;  // mesh coordinates, for flat normals and the eye ray
layout(location = 1) out vec3 vNormal;

// Same block as mesh.frag and render::MeshPushConstants.
layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 eye;
  vec4 light;
  uvec4 misc;
  uvec4 outline;
} pc;

void main() {
  vPosition = inPosition;
  vNormal = inNormal;
  gl_Position = pc.mvp * vec4(inPosition, 1.0);
}
