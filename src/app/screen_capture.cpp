#include "app/screen_capture.h"

#include <iostream>
#include <utility>
#include <vector>

#include "gpu/image.h"
#include "io/png.h"

namespace jz::app {

void ScreenCapture::record(VkCommandBuffer cmd, VkImage image, VkExtent2D extent) {
  const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
  if (buffer_.size() != bytes)
    buffer_ = gpu::Buffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Readback);
  VkImageMemoryBarrier b =
      gpu::imageBarrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, 0, VK_ACCESS_TRANSFER_READ_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                       nullptr, 0, nullptr, 1, &b);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer_.handle(), 1, &region);
  b.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  b.dstAccessMask = 0;
  b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  b.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT,
                       0, 0, nullptr, 0, nullptr, 1, &b);
  gpu::barrierToHost(cmd, buffer_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
}

void ScreenCapture::write(const std::filesystem::path& path, VkExtent2D extent, bool bgra) {
  const std::size_t bytes = std::size_t(extent.width) * extent.height * 4;
  std::vector<std::uint8_t> rgba(bytes);
  buffer_.read(rgba.data(), bytes);
  if (bgra)
    for (std::size_t i = 0; i < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  io::writePng(path, int(extent.width), int(extent.height), rgba);
  std::cout << "wrote " << path.string() << "\n";
}

}  // namespace jz::app
