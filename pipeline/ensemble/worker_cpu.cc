#include "pipeline/ensemble/worker_cpu.h"

#include <ctime>

namespace smc::ensemble {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

WorkerCpu::WorkerCpu() : owner_(std::this_thread::get_id()), owner_start_s_(ThreadCpuSeconds()) {}

void WorkerCpu::Mark() { last_s_[std::this_thread::get_id()] = ThreadCpuSeconds(); }

double WorkerCpu::TotalSeconds() const {
  double total = 0.0;
  for (const auto& [id, s] : last_s_) total += id == owner_ ? s - owner_start_s_ : s;
  return total;
}

}  // namespace smc::ensemble
