#pragma once
// Vulkan result checking that throws jz::Error(GpuError) and never exits (vk-bootstrap style):
// a failed call is reported as "<call> failed: VK_ERROR_...".
#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

#include "core/error.h"

namespace jz::gpu {

/// The enumerator name of r, e.g. "VK_ERROR_DEVICE_LOST".
std::string_view toString(VkResult r);

/// Throws jz::Error(GpuError, "<what> failed: <name of r>") unless r is VK_SUCCESS.
inline void vkCheck(VkResult r, const char* what) {
  if (r != VK_SUCCESS)
    throw Error(ErrorCode::GpuError, std::string(what) + " failed: " + std::string(toString(r)));
}

}  // namespace jz::gpu

/// Checks a Vulkan call that returns VkResult; throws jz::Error(GpuError) on anything but
/// VK_SUCCESS (callers that expect VK_TIMEOUT/VK_INCOMPLETE test the result themselves).
#define JZ_VK_CHECK(call) ::jz::gpu::vkCheck((call), #call)
