// The viewer's screen target and UI layer on a real swapchain (a GLFW window under
// `xvfb-run -a`, lavapipe, the validation layer): made, remade after the swapchain is
// recreated (as FrameRenderer::fitWindow does on a resize), and dropped with a context of the
// test's own, so that vkDestroyDevice, where the layer names every object still alive, would
// report a framebuffer, pass or pool that was not destroyed.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "app/imgui_layer.h"
#include "app/window_context.h"
#include "gpu/context.h"
#include "gpu/swapchain.h"
#include "render/mesh_pass.h"
#include "render/screen_target.h"

using namespace jz;

namespace {

TEST(ViewerTargets, RemadeAfterASwapchainRecreateAndNothingIsLeftWhenTheDeviceGoes) {
  std::optional<app::PlainWindow> plain;
  ASSERT_NO_THROW(plain.emplace(320, 240, "test_gpu_viewer_targets")) << "needs a display: run under xvfb-run -a";
  GLFWwindow* window = plain->get();
  testing::internal::CaptureStderr();
  {
    gpu::ContextOptions co = app::windowContextOptions(window);
    co.validation = true;
    gpu::Context ctx(co);
    gpu::Swapchain swapchain(ctx, {320, 240});
    render::MeshPass pass(ctx, render::screenPassFormats(swapchain.format()));
    render::MeshPass cachePass(ctx, render::cachePassFormats(swapchain.format()));
    {
      app::ImGuiLayer imgui(ctx, swapchain, window, 1.0f);
      auto screen = std::make_unique<render::ScreenTarget>(ctx, pass, swapchain, &cachePass, 0.5);
      for (int round = 0; round < 2; ++round) {
        SCOPED_TRACE(round);
        EXPECT_EQ(screen->swapchainGeneration(), swapchain.generation());
        EXPECT_EQ(screen->extent().width, swapchain.extent().width);
        for (std::uint32_t i = 0; i < swapchain.imageCount(); ++i) EXPECT_NE(screen->framebuffer(i), VK_NULL_HANDLE);
        EXPECT_EQ(screen->hasCache(), swapchain.canCopyIn());
        if (screen->hasCache()) {
          EXPECT_NE(screen->cacheFramebuffer(), VK_NULL_HANDLE);
        }
        if (screen->hasReduced()) {
          EXPECT_NE(screen->reducedFramebuffer(), VK_NULL_HANDLE);
          EXPECT_LT(screen->reducedExtent().width, screen->extent().width);
        }
        // What FrameRenderer::fitWindow does.
        const std::uint64_t generation = swapchain.generation();
        screen.reset();
        swapchain.recreate({320, 240});
        EXPECT_GT(swapchain.generation(), generation);
        screen = std::make_unique<render::ScreenTarget>(ctx, pass, swapchain, &cachePass, 0.5);
        imgui.onSwapchainRecreated(swapchain);
      }
      EXPECT_EQ(ctx.validationMessageCount(), 0u);
    }
    EXPECT_EQ(ctx.validationMessageCount(), 0u);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  plain.reset();
  EXPECT_EQ(err.find("vulkan"), std::string::npos) << err;
}

}  // namespace
