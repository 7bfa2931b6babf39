#include "pipeline/optimise/once_cache.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace smc::opt {
namespace {

TEST(OnceCache, ComputesOnceUnderConcurrency) {
  OnceCache<std::vector<double>> cache;
  std::atomic<int> computations{0};
  std::atomic<bool> go{false};
  constexpr int kThreads = 8;
  std::atomic<int> arrived{0};
  std::vector<const std::vector<double>*> got(kThreads, nullptr);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      while (!go) std::this_thread::yield();
      ++arrived;
      got[t] = &cache.Get("ss3_head basic", [&] {
        ++computations;
        // The first computation runs until every thread has come to the cache (no sleep: the
        // others are then in Get, waiting, or about to find the key taken).
        while (arrived < kThreads) std::this_thread::yield();
        return std::vector<double>{0.3412, 1.0};
      });
    });
  go = true;
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(computations, 1);
  for (const auto* v : got) {
    EXPECT_EQ(v, got[0]);  // the same object for every caller
    EXPECT_EQ(*v, (std::vector<double>{0.3412, 1.0}));
  }
  EXPECT_EQ(cache.Size(), 1u);
  EXPECT_TRUE(cache.Contains("ss3_head basic"));
  EXPECT_FALSE(cache.Contains("ss4_beam basic"));
}

TEST(OnceCache, DistinctKeysAreComputedSeparately) {
  OnceCache<std::string> cache;
  std::atomic<int> computations{0};
  std::vector<std::thread> threads;
  const std::vector<std::string> keys = {"a", "b", "a", "c", "b", "a"};
  for (const std::string& key : keys)
    threads.emplace_back([&, key] {
      EXPECT_EQ(cache.Get(key,
                          [&] {
                            ++computations;
                            return key + "!";
                          }),
                key + "!");
    });
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(computations, 3);
  EXPECT_EQ(cache.Size(), 3u);
}

TEST(OnceCache, ExceptionIsStoredAndRethrownToEveryCaller) {
  OnceCache<int> cache;
  int computations = 0;
  auto failing = [&]() -> int {
    ++computations;
    throw std::runtime_error("scenario ss5: unknown sea state");
  };
  for (int i = 0; i < 2; ++i) {
    try {
      cache.Get("ss5", failing);
      FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "scenario ss5: unknown sea state");
    }
  }
  EXPECT_EQ(computations, 1);
}

}  // namespace
}  // namespace smc::opt
