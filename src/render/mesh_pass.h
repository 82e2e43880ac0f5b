#pragma once
// The mesh pass: one render pass + pipeline writing paper-shaded colour, a triangle-ID
// attachment (R32_UINT: gl_PrimitiveID + base) and depth. Built from formats and final layouts
// only, so the offscreen renderer (TRANSFER_SRC for readback) and the later viewer (a swapchain
// image, PRESENT_SRC) share it. Viewport and scissor are dynamic: resizing needs no new pipeline.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "core/math.h"
#include "gpu/context.h"
#include "gpu/handle.h"
#include "render/gpu_mesh.h"
#include "view/camera.h"

namespace jz::render {

struct MeshPassFormats {
  VkFormat color = VK_FORMAT_R8G8B8A8_SRGB;  // shader writes linear; sRGB formats encode
  VkFormat triangleId = VK_FORMAT_R32_UINT;
  VkFormat depth = VK_FORMAT_D32_SFLOAT;
  VkImageLayout colorFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkImageLayout triangleIdFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkImageLayout depthFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  /// false: every frame starts from a clear. true: the pass draws over what the attachments
  /// hold, found in TRANSFER_DST_OPTIMAL (copied in; the viewer draws its preview over a
  /// cached frame of the model while something is dragged).
  bool loadContents = false;
};

/// Paper look. Colours are sRGB in [0, 1] as one would type them (#C8102E = 200,16,46).
/// The defaults are the plain "shaded" look; render/look_settings.h sets up the others.
struct PaperShading {
  glm::vec3 front{200 / 255.0f, 16 / 255.0f, 46 / 255.0f};  // paper red, #C8102E
  glm::vec3 back{122 / 255.0f, 10 / 255.0f, 30 / 255.0f};   // the inside, darker, #7A0A1E
  float ambient = 0.2f;  // share of the colour that faces away from the light keep
  /// Interpolated vertex normals where the GpuMesh has them (crease-split at upload), so
  /// facets of a smooth mesh do not compete with its holes; false: flat per-face shading.
  bool smooth = true;
  /// The front colour as it is, no light (the projected 2D paper-cut, paper Fig. 11).
  bool unlit = false;
  /// Back faces are not drawn: a hole shows what lies behind the model (the background)
  /// instead of the model's inside.
  bool hideBackFaces = false;
  /// Outline where the surface ends (boundary edges: the rims of holes), drawn as screen-space
  /// lines of outlineWidthPx pixels. Rim pixels carry the boundary face's triangle ID and a
  /// depth pulled slightly towards the eye, so leave it off for frames used for picking.
  bool outline = false;
  glm::vec3 outlineColour{232 / 255.0f, 176 / 255.0f, 74 / 255.0f};  // gold, #E8B04A
  float outlineWidthPx = 2.0f;
};

/// Flags in MeshPushConstants::misc.w (shaders/mesh.frag).
enum MeshFlags : std::uint32_t {
  kMeshSmooth = 1u,          // the normal attribute holds vertex normals
  kMeshUnlit = 2u,
  kMeshHideBackFaces = 4u,
};

/// Push-constant block of shaders/mesh.vert, mesh.frag, outline.vert and outline.frag
/// (std430 layout, 128 bytes: the minimum every device guarantees).
struct MeshPushConstants {
  glm::mat4 mvp;    // mesh coordinates (relative to centre) -> clip
  glm::vec4 eye;    // xyz: eye in mesh coordinates
  glm::vec4 light;  // xyz: unit direction towards the key light; w: ambient
  glm::uvec4 misc;  // x: base triangle id; y, z: front, back colour as sRGB RGBA8; w: MeshFlags
  glm::uvec4 outline;  // x, y: viewport in pixels; z: outline width (float bits); w: colour RGBA8
};

/// Constants for drawing a mesh whose vertices were uploaded relative to centre.
/// The key light comes from the upper left, in front of the viewer, fixed to the camera.
MeshPushConstants meshPushConstants(const Camera& camera, const Vec3& centre,
                                    const PaperShading& shading, std::uint32_t baseTriangleId);

class MeshPass {
 public:
  /// Throws jz::Error(GpuError) when a format cannot be rendered to on this device.
  MeshPass(gpu::Context& ctx, const MeshPassFormats& formats);
  MeshPass(const MeshPass&) = delete;
  MeshPass& operator=(const MeshPass&) = delete;

  [[nodiscard]] VkRenderPass renderPass() const { return renderPass_.get(); }
  [[nodiscard]] const MeshPassFormats& formats() const { return formats_; }

  /// Inside a begun render pass of renderPass(): binds the pipeline, sets viewport/scissor to
  /// extent, pushes constants and draws indexCount indices (uint32) of positions (vec3 float).
  /// Flat shading (no normals given), no outline.
  void recordDraw(VkCommandBuffer cmd, VkExtent2D extent, VkBuffer positions, VkBuffer indices,
                  std::uint32_t indexCount, const MeshPushConstants& constants) const;
  /// The same for an uploaded mesh with everything the look asks for: its vertex normals
  /// (when constants ask for smooth shading) and, when drawOutline, its rim edges on top.
  void recordDraw(VkCommandBuffer cmd, VkExtent2D extent, const GpuMesh& mesh,
                  const MeshPushConstants& constants, bool drawOutline) const;

 private:
  MeshPassFormats formats_;
  // Destroyed in reverse: the pipelines, their layout, the render pass.
  gpu::Handle<vkDestroyRenderPass> renderPass_;
  gpu::Handle<vkDestroyPipelineLayout> layout_;
  gpu::Handle<vkDestroyPipeline> pipeline_;
  gpu::Handle<vkDestroyPipeline> outlinePipeline_;  // rim edges as screen-space quads
};

}  // namespace jz::render
