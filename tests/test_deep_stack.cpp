// core/deep_stack.h: a computation on a thread with a deep stack returns its result, rethrows
// its exception, and survives a recursion far deeper than the 8 MiB main stack allows (what
// CGAL's face walk needs on large arrangements; geom2's Boolean operations run there).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/deep_stack.h"
#include "core/error.h"

namespace {

// About 100 bytes of stack per level (more under ASan); the buffer keeps the frames from
// being merged.
int descend(int depth) {
  volatile char pad[64];
  pad[0] = char(depth);
  if (depth == 0) return pad[0];
  return descend(depth - 1) + (pad[0] & 1);
}

}  // namespace

TEST(DeepStack, RunsARecursionDeeperThanTheMainStackHolds) {
  // 500k levels: ~50 MB of stack, six times the default 8 MiB main stack.
  const int depth = 500000;
  const int odd = jz::withDeepStack([&] { return descend(depth); });
  EXPECT_EQ(odd, depth / 2);
}

TEST(DeepStack, ReturnsResultsAndRethrowsErrorsToTheCaller) {
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id ranOn;
  const std::string s = jz::withDeepStack([&] {
    ranOn = std::this_thread::get_id();
    return std::string("paper");
  });
  EXPECT_EQ(s, "paper");
  EXPECT_NE(ranOn, caller);
  try {
    jz::withDeepStack([]() -> int { throw jz::Error(jz::ErrorCode::InvalidArgument, "bad outline"); });
    ADD_FAILURE() << "nothing thrown";
  } catch (const jz::Error& e) {
    EXPECT_EQ(e.code(), jz::ErrorCode::InvalidArgument);
    EXPECT_STREQ(e.what(), "bad outline");
  }
  EXPECT_THROW(jz::withDeepStack([]() -> int { throw std::runtime_error("x"); }), std::runtime_error);
  // Nested calls run in place; callers on several threads take turns and each gets its own result.
  EXPECT_EQ(jz::withDeepStack([] { return jz::withDeepStack([] { return 7; }) + 1; }), 8);
  std::vector<std::thread> threads;
  std::vector<int> got(8, 0);
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) got[std::size_t(t)] += jz::withDeepStack([&] { return descend(1000 + t) >= 0 ? t : -1; });
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 8; ++t) EXPECT_EQ(got[std::size_t(t)], 50 * t) << "thread " << t;
}
