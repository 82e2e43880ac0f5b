#pragma once
// A screenshot of the window: the swapchain image copied into a host-visible buffer at the end
// of the frame's commands (left ready to present), written as a PNG once the frame is done.
#include <vulkan/vulkan.h>

#include <filesystem>

#include "gpu/buffer.h"
#include "gpu/context.h"

namespace jz::app {

class ScreenCapture {
 public:
  explicit ScreenCapture(gpu::Context& ctx) : ctx_(ctx) {}
  /// Records the copy of image (PRESENT_SRC, extent) into the buffer, and back to PRESENT_SRC.
  void record(VkCommandBuffer cmd, VkImage image, VkExtent2D extent);
  /// After the commands completed: the copy as a PNG at path (bgra: the swapchain's format
  /// stores blue first). Says "wrote PATH" on stdout.
  void write(const std::filesystem::path& path, VkExtent2D extent, bool bgra);

 private:
  gpu::Context& ctx_;
  gpu::Buffer buffer_;
};

}  // namespace jz::app
