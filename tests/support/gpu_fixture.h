#pragma once
// One Vulkan context per test executable (creating one costs time on lavapipe), with
// validation on; every test fails if the validation layer reported anything so far.
#include <gtest/gtest.h>

#include "gpu/context.h"

namespace jz::test {

inline gpu::Context& gpuContext() {
  static gpu::Context ctx(gpu::ContextOptions{.validation = true});
  return ctx;
}

class GpuTest : public ::testing::Test {
 protected:
  static gpu::Context& ctx() { return gpuContext(); }
  void TearDown() override {
    EXPECT_TRUE(gpuContext().validationEnabled());
    EXPECT_EQ(gpuContext().validationMessageCount(), 0u)
        << "Vulkan validation reported problems (logged above)";
  }
};

}  // namespace jz::test
