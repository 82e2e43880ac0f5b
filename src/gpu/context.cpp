#include "gpu/context.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "core/log.h"
#include "gpu/vk_check.h"

namespace jz::gpu {
namespace {

// Sanitized builds only (tools/jz test --sanitize): the Vulkan loader unloads the driver and
// layers at vkDestroyInstance, and what they still held then shows in LeakSanitizer's report
// as <unknown module>, which no suppression can name. Pinned (RTLD_NODELETE), they stay mapped
// and tools/sanitize/lsan.supp names them; our own leaks still fail the run.
void keepDriversLoadedForLeakReports() {
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
  static const bool pinned = [] {
    for (const char* lib : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so"})
      dlopen(lib, RTLD_NOW | RTLD_NODELETE);  // absent ones are simply not pinned
    return true;
  }();
  (void)pinned;
#endif
#endif
}

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// Long enough for a 1M-face frame on lavapipe, short enough to turn a hang into an error.
constexpr std::uint64_t kFenceTimeoutNs = 120ull * 1000 * 1000 * 1000;

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data,
                                             void* user) {
  static_cast<Context*>(user)->onValidationMessage(severity, data->pMessage);
  return VK_FALSE;  // never abort the call: the count is what fails a test
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(Context* self) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = debugCallback;
  info.pUserData = self;
  return info;
}

bool hasLayer(const char* name) {
  std::uint32_t n = 0;
  JZ_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
  std::vector<VkLayerProperties> layers(n);
  JZ_VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, name) == 0;
  });
}

bool hasInstanceExtension(const char* layer, const char* name) {
  std::uint32_t n = 0;
  JZ_VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &n, nullptr));
  std::vector<VkExtensionProperties> exts(n);
  JZ_VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &n, exts.data()));
  return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

bool hasDeviceExtension(VkPhysicalDevice pd, const std::string& name) {
  std::uint32_t n = 0;
  JZ_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
  std::vector<VkExtensionProperties> exts(n);
  JZ_VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data()));
  return std::any_of(exts.begin(), exts.end(),
                     [&](const VkExtensionProperties& e) { return name == e.extensionName; });
}

// Lower is better: real GPUs before the CPU rasterizer, which is still accepted.
int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

}  // namespace

void detail::destroySurface(VkInstance instance, VkSurfaceKHR surface,
                            const VkAllocationCallbacks* allocator) {
  auto destroy = reinterpret_cast<PFN_vkDestroySurfaceKHR>(
      vkGetInstanceProcAddr(instance, "vkDestroySurfaceKHR"));
  if (destroy) destroy(instance, surface, allocator);
}

void detail::destroyMessenger(VkInstance instance, VkDebugUtilsMessengerEXT messenger,
                              const VkAllocationCallbacks* allocator) {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, messenger, allocator);
}

// A throwing constructor runs no destructor, but the handles made so far destroy themselves.
Context::Context(const ContextOptions& options) {
  createInstance(options);
  pickPhysicalDevice(options);
  createDevice(options);
  log::info("vulkan device: ", props_.deviceName, isCpuDevice() ? " (cpu)" : "",
            messenger_ ? ", validation layer on" : "");
}

// The members then destroy the fence, the pool, the device, the surface, the messenger and
// the instance, in that order (the reverse of their declaration).
Context::~Context() {
  if (device_) vkDeviceWaitIdle(device_.get());
}

void Context::onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                  const char* text) {
  ++messages_;
  log::warn("vulkan ",
            severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning", ": ",
            text ? text : "");
}

void Context::createInstance(const ContextOptions& options) {
  std::uint32_t loaderVersion = VK_API_VERSION_1_0;
  auto enumerateVersion = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
      vkGetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
  if (enumerateVersion) enumerateVersion(&loaderVersion);
  if (loaderVersion < VK_API_VERSION_1_2)
    throw Error(ErrorCode::GpuError, "the Vulkan loader is older than 1.2");

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  for (const auto& e : options.instanceExtensions) extensions.push_back(e.c_str());

  VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo(this);
  VkValidationFeatureEnableEXT syncFeature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  const void* next = nullptr;
  if (options.validation) {
    if (!hasLayer(kValidationLayer))
      throw Error(ErrorCode::GpuError,
                  "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                  "(Debian: vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    // Chained into the instance info as well, so instance creation itself is validated.
    next = &debugInfo;
    if (options.synchronizationValidation &&
        hasInstanceExtension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      features.enabledValidationFeatureCount = 1;
      features.pEnabledValidationFeatures = &syncFeature;
      features.pNext = &debugInfo;
      next = &features;
    }
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = options.applicationName.c_str();
  app.pEngineName = "jianzhi";
  app.apiVersion = VK_API_VERSION_1_2;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = next;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = std::uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  keepDriversLoadedForLeakReports();
  const VkResult r = vkCreateInstance(&info, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error(ErrorCode::GpuError,
                "no Vulkan driver found (install mesa-vulkan-drivers for lavapipe)");
  vkCheck(r, "vkCreateInstance");
  instance_ = Handle<vkDestroyInstance>(instance);

  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw Error(ErrorCode::GpuError, "vkCreateDebugUtilsMessengerEXT not found");
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    JZ_VK_CHECK(create(instance, &debugInfo, nullptr, &messenger));
    messenger_ = Handle<detail::destroyMessenger>(instance, messenger);
  }
  if (options.createSurface) {
    surface_ = Handle<detail::destroySurface>(instance, options.createSurface(instance));
    if (!surface_) throw Error(ErrorCode::GpuError, "createSurface returned no surface");
  }
}

void Context::pickPhysicalDevice(const ContextOptions& options) {
  std::uint32_t n = 0;
  JZ_VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &n, nullptr));
  std::vector<VkPhysicalDevice> devices(n);
  if (n) JZ_VK_CHECK(vkEnumeratePhysicalDevices(instance_.get(), &n, devices.data()));
  if (devices.empty())
    throw Error(ErrorCode::GpuError,
                "no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");

  PFN_vkGetPhysicalDeviceSurfaceSupportKHR surfaceSupport = nullptr;
  if (surface_)
    surfaceSupport = reinterpret_cast<PFN_vkGetPhysicalDeviceSurfaceSupportKHR>(
        vkGetInstanceProcAddr(instance_.get(), "vkGetPhysicalDeviceSurfaceSupportKHR"));

  int bestRank = 1 << 30;
  std::string rejected;
  for (VkPhysicalDevice pd : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    VkPhysicalDeviceFeatures f;
    vkGetPhysicalDeviceFeatures(pd, &f);
    auto reject = [&](const std::string& why) {
      rejected += std::string(" ") + p.deviceName + ": " + why + ";";
    };
    if (p.apiVersion < VK_API_VERSION_1_2) {
      reject("Vulkan < 1.2");
      continue;
    }
    if (options.requireGeometryShader && !f.geometryShader) {
      reject("no geometryShader feature (needed for gl_PrimitiveID)");
      continue;
    }
    bool extensionsOk = true;
    for (const auto& e : options.deviceExtensions)
      if (!hasDeviceExtension(pd, e)) extensionsOk = false;
    if (!extensionsOk) {
      reject("missing device extension");
      continue;
    }
    std::uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> families(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &qn, families.data());
    int family = -1;
    for (std::uint32_t i = 0; i < qn && family < 0; ++i) {
      const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
      if ((families[i].queueFlags & need) != need) continue;
      if (surfaceSupport) {
        VkBool32 ok = VK_FALSE;
        JZ_VK_CHECK(surfaceSupport(pd, i, surface_.get(), &ok));
        if (!ok) continue;
      }
      family = int(i);
    }
    if (family < 0) {
      reject("no graphics+compute queue" + std::string(surface_ ? " that can present" : ""));
      continue;
    }
    const int rank = typeRank(p.deviceType);
    if (rank < bestRank) {
      bestRank = rank;
      physical_ = pd;
      queueFamily_ = std::uint32_t(family);
      props_ = p;
    }
  }
  if (!physical_)
    throw Error(ErrorCode::GpuError, "no suitable Vulkan device:" + rejected);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memProps_);
}

void Context::createDevice(const ContextOptions& options) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  VkPhysicalDeviceFeatures enabled{};
  enabled.geometryShader = supported.geometryShader;
  geometryShader_ = supported.geometryShader == VK_TRUE;

  std::vector<const char*> extensions;
  for (const auto& e : options.deviceExtensions) extensions.push_back(e.c_str());

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.pEnabledFeatures = &enabled;
  info.enabledExtensionCount = std::uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkDevice device = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device));
  device_ = Handle<vkDestroyDevice>(device);
  vkGetDeviceQueue(device, queueFamily_, 0, &queue_);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily_;
  VkCommandPool pool = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
  pool_ = Handle<vkDestroyCommandPool>(device, pool);

  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  JZ_VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &oneShot_));

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  JZ_VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &fence));
  fence_ = Handle<vkDestroyFence>(device, fence);
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
  int fallback = -1;
  for (std::uint32_t i = 0; i < memProps_.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const VkMemoryPropertyFlags f = memProps_.memoryTypes[i].propertyFlags;
    if ((f & required) != required) continue;
    if ((f & preferred) == preferred) return i;
    if (fallback < 0) fallback = int(i);
  }
  if (fallback < 0) throw Error(ErrorCode::GpuError, "no Vulkan memory type with the needed flags");
  return std::uint32_t(fallback);
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  JZ_VK_CHECK(vkResetCommandBuffer(oneShot_, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  JZ_VK_CHECK(vkBeginCommandBuffer(oneShot_, &begin));
  try {
    record(oneShot_);
  } catch (...) {
    vkEndCommandBuffer(oneShot_);  // leave it resettable; nothing is submitted
    throw;
  }
  JZ_VK_CHECK(vkEndCommandBuffer(oneShot_));

  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &oneShot_;
  VkFence fence = fence_.get();
  JZ_VK_CHECK(vkResetFences(device_.get(), 1, &fence));
  JZ_VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence));
  const VkResult r = vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, kFenceTimeoutNs);
  if (r == VK_TIMEOUT)
    throw Error(ErrorCode::GpuError, "vkWaitForFences timed out after 120 s");
  vkCheck(r, "vkWaitForFences");
}

}  // namespace jz::gpu
