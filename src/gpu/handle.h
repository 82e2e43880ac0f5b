#pragma once
// One owning, move-only Vulkan handle, named by the function that destroys it:
// Handle<vkDestroyBuffer> holds a VkBuffer and the VkDevice it came from and calls
// vkDestroyBuffer(device, buffer, nullptr) exactly once, when it goes out of scope, is reset or
// is assigned over. Handle<vkDestroyDevice> (no parent) does the same for the device itself.
// Members destroy in reverse order of declaration, so a class declares what others depend on
// first (memory before the buffer bound to it, the device before what it made).
// Not vulkan_raii.hpp: 1.2 MB of header, which costs every translation unit that includes it
// far more compile time and memory than vulkan.h (docs/architecture.md, "Choices measured").
#include <vulkan/vulkan.h>

#include <type_traits>
#include <utility>

namespace jz::gpu {
namespace detail {

template <typename Destroy>
struct DestroyTraits;

// void vkDestroyX(Parent, X, const VkAllocationCallbacks*): a child of a device or instance.
template <typename P, typename T>
struct DestroyTraits<void (*)(P, T, const VkAllocationCallbacks*)> {
  using Parent = P;
  using Type = T;
  static void destroy(void (*f)(P, T, const VkAllocationCallbacks*), P parent, T handle) {
    f(parent, handle, nullptr);
  }
};

// void vkDestroyX(X, const VkAllocationCallbacks*): the device or the instance.
struct NoParent {};
template <typename T>
struct DestroyTraits<void (*)(T, const VkAllocationCallbacks*)> {
  using Parent = NoParent;
  using Type = T;
  static void destroy(void (*f)(T, const VkAllocationCallbacks*), NoParent, T handle) {
    f(handle, nullptr);
  }
};

}  // namespace detail

template <auto Destroy>
class Handle {
  using Traits = detail::DestroyTraits<decltype(Destroy)>;

 public:
  using Parent = typename Traits::Parent;
  using Type = typename Traits::Type;

  Handle() = default;
  /// Takes ownership of handle, made from parent (VK_NULL_HANDLE: empty).
  Handle(Parent parent, Type handle) noexcept : parent_(parent), handle_(handle) {}
  explicit Handle(Type handle) noexcept
    requires std::is_same_v<Parent, detail::NoParent>
      : handle_(handle) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept
      : parent_(std::exchange(o.parent_, Parent{})),
        handle_(std::exchange(o.handle_, Type(VK_NULL_HANDLE))) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      parent_ = std::exchange(o.parent_, Parent{});
      handle_ = std::exchange(o.handle_, Type(VK_NULL_HANDLE));
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  [[nodiscard]] Type get() const { return handle_; }
  [[nodiscard]] explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  /// Destroys the handle now (if any) and leaves this empty.
  void reset() noexcept {
    if (handle_ != VK_NULL_HANDLE) Traits::destroy(Destroy, parent_, handle_);
    handle_ = VK_NULL_HANDLE;
    parent_ = Parent{};
  }

 private:
  Parent parent_{};
  Type handle_ = VK_NULL_HANDLE;
};

}  // namespace jz::gpu
