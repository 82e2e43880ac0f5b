#pragma once
// The Vulkan context: instance, optional validation, one device with one graphics+compute
// queue, a command pool and a one-shot submit helper. Headless by default; a window is not
// assumed anywhere, so the viewer adds its surface through ContextOptions (polyscope keeps a
// headless backend first-class; vk-bootstrap accepts a CPU device such as lavapipe).
// Not thread-safe: one thread records and submits.
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gpu/handle.h"

namespace jz::gpu {

struct ContextOptions {
  /// Enable VK_LAYER_KHRONOS_validation and count its warnings and errors
  /// (Context::validationMessageCount). Throws GpuError if the layer is not installed, so a
  /// test that asks for validation never passes without it.
  bool validation = false;
  /// With validation: also enable synchronization validation (hazards between commands).
  bool synchronizationValidation = true;
  /// gl_PrimitiveID in fragment shaders needs the geometryShader feature (lavapipe has it);
  /// the triangle-ID pass depends on it.
  bool requireGeometryShader = true;
  /// Extra instance extensions, e.g. glfwGetRequiredInstanceExtensions() for a window.
  std::vector<std::string> instanceExtensions;
  /// Extra device extensions, e.g. VK_KHR_SWAPCHAIN_EXTENSION_NAME.
  std::vector<std::string> deviceExtensions;
  /// Optional: make a presentation surface once the instance exists (glfwCreateWindowSurface).
  /// The context then owns it, only accepts a queue family that can present to it, and
  /// destroys it before the instance.
  std::function<VkSurfaceKHR(VkInstance)> createSurface;
  std::string applicationName = "jianzhi";
};

namespace detail {
// Instance-level destroyers looked up through vkGetInstanceProcAddr (extension functions).
void destroySurface(VkInstance instance, VkSurfaceKHR surface,
                    const VkAllocationCallbacks* allocator);
void destroyMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                      const VkAllocationCallbacks* allocator);
}  // namespace detail

class Context {
 public:
  /// Throws jz::Error(GpuError) when there is no Vulkan 1.2 device with a graphics+compute
  /// queue (and the requested features), or when a Vulkan call fails.
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  [[nodiscard]] VkInstance instance() const { return instance_.get(); }
  [[nodiscard]] VkPhysicalDevice physicalDevice() const { return physical_; }
  [[nodiscard]] VkDevice device() const { return device_.get(); }
  [[nodiscard]] VkQueue queue() const { return queue_; }
  [[nodiscard]] std::uint32_t queueFamily() const { return queueFamily_; }
  [[nodiscard]] VkCommandPool commandPool() const { return pool_.get(); }
  [[nodiscard]] VkSurfaceKHR surface() const { return surface_.get(); }
  [[nodiscard]] const VkPhysicalDeviceProperties& properties() const { return props_; }
  [[nodiscard]] const VkPhysicalDeviceMemoryProperties& memoryProperties() const {
    return memProps_;
  }
  [[nodiscard]] std::string deviceName() const { return props_.deviceName; }
  /// True for a software rasterizer such as lavapipe (compute_policy.h uses it).
  [[nodiscard]] bool isCpuDevice() const {
    return props_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  }
  /// Whether the geometryShader feature is enabled (gl_PrimitiveID in fragment shaders).
  [[nodiscard]] bool geometryShaderEnabled() const { return geometryShader_; }
  [[nodiscard]] bool validationEnabled() const { return bool(messenger_); }
  /// Validation and performance warnings and errors reported so far (0 without validation).
  [[nodiscard]] std::uint32_t validationMessageCount() const { return messages_.load(); }

  /// A memory type index allowed by typeBits with all of required; among those, the first
  /// with all of preferred. Throws GpuError when none has required.
  [[nodiscard]] std::uint32_t findMemoryType(std::uint32_t typeBits,
                                             VkMemoryPropertyFlags required,
                                             VkMemoryPropertyFlags preferred = 0) const;

  /// Records commands through record into a one-shot command buffer, submits it to the queue
  /// and waits on a fence until the device is done. Exceptions from record propagate and
  /// nothing is submitted.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

  /// Called by the debug messenger; public only for the C callback.
  void onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text);

 private:
  void createInstance(const ContextOptions& options);
  void pickPhysicalDevice(const ContextOptions& options);
  void createDevice(const ContextOptions& options);

  // First: the messenger counts what the layer says while the device and instance go.
  std::atomic<std::uint32_t> messages_{0};
  // Destroyed in reverse order of declaration: the device's children, the device, the
  // surface, the messenger, the instance.
  Handle<vkDestroyInstance> instance_;
  Handle<detail::destroyMessenger> messenger_;
  Handle<detail::destroySurface> surface_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceMemoryProperties memProps_{};
  Handle<vkDestroyDevice> device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  Handle<vkDestroyCommandPool> pool_;
  VkCommandBuffer oneShot_ = VK_NULL_HANDLE;  // freed with the pool
  Handle<vkDestroyFence> fence_;
  bool geometryShader_ = false;
};

}  // namespace jz::gpu
