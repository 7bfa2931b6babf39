#include "pipeline/common/cancellation.h"

#include <atomic>

namespace smc {
namespace {

std::atomic<bool> cancel_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "RequestCancel must be async-signal-safe");

}  // namespace

void RequestCancel() noexcept { cancel_requested.store(true, std::memory_order_relaxed); }
void ClearCancel() noexcept { cancel_requested.store(false, std::memory_order_relaxed); }
bool CancelRequested() noexcept { return cancel_requested.load(std::memory_order_relaxed); }

}  // namespace smc
