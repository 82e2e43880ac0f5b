#version 450
// Mesh pass, vertex stage: positions relative to the mesh centre (render/gpu_mesh.h).
layout(location = 0) in vec3 inPosition;
layout(location = 0) out vec3 vPosition;  // mesh coordinates, for flat normals and the eye ray

// Same block as mesh.frag and render::MeshPushConstants.
layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 eye;
  vec4 light;
  uvec4 misc;
} pc;

void main() {
  vPosition = inPosition;
  gl_Position = pc.mvp * vec4(inPosition, 1.0);
}
