#include "pipeline/ensemble/worker_cpu.h"

#include "pipeline/common/cpu_clock.h"

namespace smc::ensemble {

WorkerCpu::WorkerCpu() : owner_(std::this_thread::get_id()), owner_start_s_(ThreadCpuSeconds()) {}

void WorkerCpu::Mark() { last_s_[std::this_thread::get_id()] = ThreadCpuSeconds(); }

double WorkerCpu::TotalSeconds() const {
  double total = 0.0;
  for (const auto& [id, s] : last_s_) total += id == owner_ ? s - owner_start_s_ : s;
  return total;
}

}  // namespace smc::ensemble
