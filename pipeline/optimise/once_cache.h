#pragma once
// A memo for values that are pure functions of a string key (an optimisation named
// by its case, say "ss3_head basic"), shared by report jobs that run in parallel in
// one process: the first caller of a key computes the value, later and concurrent
// callers of the same key wait for it and get the same object. Different keys are
// computed concurrently (the lock is never held while computing).
//
// Because each value is computed once from its key alone, what callers see does not
// depend on the number of threads or on which job asked first.
//
// If the computation throws, the exception is stored and rethrown to every caller of
// that key (a pure function would throw again). A computation must not ask the same
// cache for its own key: it would wait for itself.
#include <cstddef>
#include <future>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace smc::opt {

template <class V>
class OnceCache {
 public:
  // The value for `key`, computing it with compute() (no arguments, returns V) if no
  // caller has started to. The reference stays valid as long as the cache lives.
  template <class Fn>
  const V& Get(const std::string& key, Fn&& compute) {
    std::shared_future<V> future;
    std::promise<V> promise;
    bool first = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(key);
      if (it == entries_.end()) {
        future = promise.get_future().share();
        entries_.emplace(key, future);
        first = true;
      } else {
        future = it->second;
      }
    }
    if (first) {
      try {
        promise.set_value(std::forward<Fn>(compute)());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return future.get();
  }

  bool Contains(const std::string& key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.count(key) != 0;
  }

  std::size_t Size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_future<V>> entries_;
};

}  // namespace smc::opt
