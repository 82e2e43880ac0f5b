// gpu::Handle: moving leaves the source empty and every handle is destroyed exactly once, counted
// through fake destroyers; then the real classes built on it (buffers, images, pipelines, the
// context) on lavapipe, where the validation layer reports a double destroy at once and a
// leaked object when the device is destroyed.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "gpu/buffer.h"
#include "gpu/command_buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/gpu_face_distance.h"
#include "gpu/handle.h"
#include "gpu/image.h"
#include "gpu/shader.h"
#include "gpu_fixture.h"
#include "soup_meshes.h"
#include "spv/face_distance_comp.h"

namespace jz {
namespace {

// Every destroy call, as (parent, handle) -> how many times.
std::map<std::pair<std::uintptr_t, std::uintptr_t>, int> gDestroyed;
int gDestroyCalls = 0;

void fakeDestroyBuffer(VkDevice device, VkBuffer buffer, const VkAllocationCallbacks* alloc) {
  EXPECT_EQ(alloc, nullptr);
  ++gDestroyCalls;
  ++gDestroyed[{reinterpret_cast<std::uintptr_t>(device), reinterpret_cast<std::uintptr_t>(buffer)}];
}

void fakeDestroyDevice(VkDevice device, const VkAllocationCallbacks* alloc) {
  EXPECT_EQ(alloc, nullptr);
  ++gDestroyCalls;
  ++gDestroyed[{0, reinterpret_cast<std::uintptr_t>(device)}];
}

using FakeBuffer = gpu::Handle<fakeDestroyBuffer>;
using FakeDevice = gpu::Handle<fakeDestroyDevice>;

VkDevice fakeDevice(std::uintptr_t v) { return reinterpret_cast<VkDevice>(v); }
VkBuffer fakeBuffer(std::uintptr_t v) { return reinterpret_cast<VkBuffer>(v); }

int destroyedCount(std::uintptr_t device, std::uintptr_t buffer) {
  const auto it = gDestroyed.find({device, buffer});
  return it == gDestroyed.end() ? 0 : it->second;
}

class HandleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    gDestroyed.clear();
    gDestroyCalls = 0;
  }
};

TEST_F(HandleTest, DestroysOnceWithItsParentAtScopeEnd) {
  {
    FakeBuffer h(fakeDevice(7), fakeBuffer(0x10));
    EXPECT_TRUE(h);
    EXPECT_EQ(h.get(), fakeBuffer(0x10));
    EXPECT_EQ(gDestroyCalls, 0);
  }
  EXPECT_EQ(gDestroyCalls, 1);
  EXPECT_EQ(destroyedCount(7, 0x10), 1);
}

TEST_F(HandleTest, EmptyHandlesDestroyNothing) {
  {
    FakeBuffer a;
    FakeBuffer b(fakeDevice(7), VK_NULL_HANDLE);
    EXPECT_FALSE(a);
    EXPECT_FALSE(b);
    a.reset();
  }
  EXPECT_EQ(gDestroyCalls, 0);
}

TEST_F(HandleTest, MoveConstructionLeavesTheSourceEmpty) {
  {
    FakeBuffer a(fakeDevice(7), fakeBuffer(0x10));
    FakeBuffer b(std::move(a));
    EXPECT_FALSE(a);  // NOLINT(bugprone-use-after-move): the state after a move is the point
    EXPECT_EQ(a.get(), VK_NULL_HANDLE);
    EXPECT_EQ(b.get(), fakeBuffer(0x10));
    EXPECT_EQ(gDestroyCalls, 0);
    a.reset();  // the emptied source owns nothing
    EXPECT_EQ(gDestroyCalls, 0);
  }
  EXPECT_EQ(gDestroyCalls, 1);
  EXPECT_EQ(destroyedCount(7, 0x10), 1);
}

TEST_F(HandleTest, MoveAssignmentDestroysWhatWasHeldFirst) {
  {
    FakeBuffer a(fakeDevice(7), fakeBuffer(0x10));
    FakeBuffer b(fakeDevice(8), fakeBuffer(0x20));
    b = std::move(a);
    EXPECT_EQ(gDestroyCalls, 1);
    EXPECT_EQ(destroyedCount(8, 0x20), 1);  // with its own parent, not the new one's
    EXPECT_FALSE(a);                        // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(b.get(), fakeBuffer(0x10));
    FakeBuffer& same = b;
    b = std::move(same);  // self-assignment keeps it
    EXPECT_EQ(b.get(), fakeBuffer(0x10));
    EXPECT_EQ(gDestroyCalls, 1);
  }
  EXPECT_EQ(gDestroyCalls, 2);
  EXPECT_EQ(destroyedCount(7, 0x10), 1);
}

TEST_F(HandleTest, ResetDestroysNowAndOnlyOnce) {
  FakeBuffer a(fakeDevice(7), fakeBuffer(0x10));
  a.reset();
  EXPECT_EQ(gDestroyCalls, 1);
  EXPECT_FALSE(a);
  a.reset();
  a = FakeBuffer(fakeDevice(7), fakeBuffer(0x30));
  EXPECT_EQ(gDestroyCalls, 1);
  a = FakeBuffer();
  EXPECT_EQ(gDestroyCalls, 2);
  EXPECT_EQ(destroyedCount(7, 0x10), 1);
  EXPECT_EQ(destroyedCount(7, 0x30), 1);
}

TEST_F(HandleTest, AVectorThatReallocatesDestroysEachExactlyOnce) {
  // As the swapchain keeps its views and semaphores.
  constexpr int n = 100;
  {
    std::vector<FakeBuffer> v;
    for (int i = 1; i <= n; ++i) v.emplace_back(fakeDevice(7), fakeBuffer(std::uintptr_t(i) * 16));
    EXPECT_EQ(gDestroyCalls, 0);
    v.erase(v.begin());  // shifts the rest down by move assignment
    EXPECT_EQ(gDestroyCalls, 1);
    EXPECT_EQ(destroyedCount(7, 16), 1);
  }
  EXPECT_EQ(gDestroyCalls, n);
  for (int i = 1; i <= n; ++i) EXPECT_EQ(destroyedCount(7, std::uintptr_t(i) * 16), 1) << i;
}

TEST_F(HandleTest, AHandleWithoutParentCallsTheTwoArgumentDestroyer) {
  {
    FakeDevice d(fakeDevice(0x40));
    FakeDevice e(std::move(d));
    EXPECT_FALSE(d);  // NOLINT(bugprone-use-after-move)
  }
  EXPECT_EQ(gDestroyCalls, 1);
  EXPECT_EQ(destroyedCount(0, 0x40), 1);
}

// The real classes: moved, reassigned and dropped while the validation layer watches.
class GpuHandles : public test::GpuTest {};

TEST_F(GpuHandles, MovedAndReassignedObjectsAreDestroyedOnceOnLavapipe) {
  gpu::Buffer a(ctx(), 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Readback);
  const VkBuffer raw = a.handle();
  gpu::Buffer b(std::move(a));
  EXPECT_EQ(a.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
  EXPECT_FALSE(a.hostVisible());
  EXPECT_EQ(b.handle(), raw);
  b = gpu::Buffer(ctx(), 512, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::DeviceLocal);
  gpu::Buffer& same = b;
  b = std::move(same);
  EXPECT_EQ(b.size(), 512u);

  gpu::Image image(ctx(), {16, 16}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                   VK_IMAGE_ASPECT_COLOR_BIT);
  gpu::Image other(std::move(image));
  EXPECT_EQ(image.handle(), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(image.view(), VK_NULL_HANDLE);
  other = gpu::Image(ctx(), {8, 8}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                     VK_IMAGE_ASPECT_COLOR_BIT);
  EXPECT_EQ(other.extent().width, 8u);

  std::vector<gpu::Handle<vkDestroySemaphore>> semaphores;
  for (int i = 0; i < 8; ++i) {
    VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateSemaphore(ctx().device(), &info, nullptr, &s), VK_SUCCESS);
    semaphores.emplace_back(ctx().device(), s);
  }
  semaphores.erase(semaphores.begin() + 2);
  { gpu::ComputePipeline p(ctx(), JZ_SPIRV(jz_spv_face_distance_comp), 2, 32); }
  EXPECT_EQ(ctx().validationMessageCount(), 0u);
}

TEST_F(GpuHandles, ACommandBufferIsFreedOnceToItsPoolAndRecordsAfterAMove) {
  gpu::CommandBuffer a(ctx().device(), ctx().commandPool());
  ASSERT_TRUE(a);
  const VkCommandBuffer raw = a.get();
  gpu::CommandBuffer b(std::move(a));
  EXPECT_FALSE(a);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(b.get(), raw);
  a.reset();  // the emptied source frees nothing
  gpu::CommandBuffer c(ctx().device(), ctx().commandPool());
  c = std::move(b);  // frees c's own buffer first
  EXPECT_EQ(c.get(), raw);
  gpu::CommandBuffer& same = c;
  c = std::move(same);
  ASSERT_EQ(c.get(), raw);
  // Still a live command buffer: it records and submits.
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  ASSERT_EQ(vkBeginCommandBuffer(c.get(), &begin), VK_SUCCESS);
  ASSERT_EQ(vkEndCommandBuffer(c.get()), VK_SUCCESS);
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  const VkCommandBuffer cmd = c.get();
  submit.pCommandBuffers = &cmd;
  ASSERT_EQ(vkQueueSubmit(ctx().queue(), 1, &submit, VK_NULL_HANDLE), VK_SUCCESS);
  ASSERT_EQ(vkQueueWaitIdle(ctx().queue()), VK_SUCCESS);
  c.reset();
  EXPECT_FALSE(c);
  c.reset();
  EXPECT_EQ(ctx().validationMessageCount(), 0u);
}

TEST_F(GpuHandles, AnAttachmentImageTakesItsAspectAndUsageFromItsFormat) {
  const gpu::Image color = gpu::attachmentImage(ctx(), {8, 4}, VK_FORMAT_R32_UINT, VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  const gpu::Image depth = gpu::attachmentImage(ctx(), {8, 4}, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  EXPECT_EQ(color.aspect(), VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT));
  EXPECT_EQ(depth.aspect(), VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT));
  EXPECT_EQ(depth.extent().width, 8u);
  EXPECT_EQ(depth.format(), VK_FORMAT_D32_SFLOAT);
  EXPECT_NE(depth.view(), VK_NULL_HANDLE);
  // A depth image made with COLOR_ATTACHMENT usage (or a view with the colour aspect) is what
  // the validation layer would report here.
  EXPECT_EQ(ctx().validationMessageCount(), 0u);
}

// A context of its own, destroyed inside the test: vkDestroyDevice is where the validation
// layer names every object still alive, and ~Context is where its messenger still listens.
TEST(GpuHandlesLeaks, NothingIsLeftWhenTheDeviceIsDestroyed) {
  testing::internal::CaptureStderr();
  {
    gpu::Context ctx(gpu::ContextOptions{.validation = true});
    gpu::Buffer buffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
    gpu::Buffer moved = std::move(buffer);
    gpu::GpuFaceDistance distance(ctx, test::icosphere(2));
    EXPECT_EQ(distance.distances(Vec3(2, 0, 0)).size(), test::icosphere(2).triangles.size());
    EXPECT_EQ(ctx.validationMessageCount(), 0u);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("vulkan"), std::string::npos) << err;
}

}  // namespace
}  // namespace jz
