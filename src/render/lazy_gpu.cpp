#include "render/lazy_gpu.h"

#include <atomic>
#include <cstdlib>
#include <string>

namespace jz::render {
namespace {
std::atomic<std::uint32_t> gValidationMessages{0};
}

gpu::Context& LazyGpu::context() {
  if (!ctx_) {
    // JZ_VULKAN_VALIDATION=1 turns the validation layer on (the CLI tests do): any message
    // then makes the command fail at exit (see ~LazyGpu).
    gpu::ContextOptions options;
    const char* v = std::getenv("JZ_VULKAN_VALIDATION");
    options.validation = v && std::string(v) == "1";
    ctx_ = std::make_unique<gpu::Context>(options);
  }
  return *ctx_;
}

std::uint32_t LazyGpu::validationMessages() const { return ctx_ ? ctx_->validationMessageCount() : 0; }

std::uint32_t validationMessagesSeen() { return gValidationMessages.load(); }

LazyGpu::~LazyGpu() {
  renderer_.reset();
  gValidationMessages += validationMessages();
}

MeshRenderer& LazyGpu::renderer() {
  if (!renderer_) renderer_ = std::make_unique<MeshRenderer>(context());
  return *renderer_;
}

}  // namespace jz::render
