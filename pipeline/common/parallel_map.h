#pragma once
// One small parallel map for independent runs (scenarios, cases, eta values):
// results come back in input order whatever the thread count, and each item is
// computed by exactly one call, so one thread and many give the same numbers. The workers read
// into the caller's input log (input_log.h).
#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "pipeline/common/input_log.h"

namespace smc {

template <typename In, typename Fn>
auto ParallelMap(const std::vector<In>& items, int threads, Fn fn)
    -> std::vector<decltype(fn(items[0]))> {
  using Out = decltype(fn(items[0]));
  std::vector<Out> out(items.size());
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(items.size())));
  if (n == 1) {
    for (size_t i = 0; i < items.size(); ++i) out[i] = fn(items[i]);
    return out;
  }
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(items.size());
  std::vector<std::thread> pool;
  InputLog* const log = CurrentInputLog();
  for (int t = 0; t < n; ++t)
    pool.emplace_back([&, log] {
      const ScopedInputLog attach(log);
      for (size_t i = next++; i < items.size(); i = next++) {
        try {
          out[i] = fn(items[i]);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    });
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace smc
