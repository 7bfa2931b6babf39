#include "pipeline/bench/wave_ensemble.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "pipeline/ensemble/periscope_members.h"

namespace smc::bench {
namespace {

double ProcessSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

WaveEnsembleTiming TimeWaveMembers(const SuboffModel& model, const periscope::SeaCase& sea,
                                   const periscope::Design& design,
                                   const periscope::Protocol& protocol, int members, int threads,
                                   unsigned long long seed, bool vectorised_loads, bool phases_only) {
  ensemble::PeriscopeSetup setup;
  setup.sea = sea.spec;
  setup.protocol = protocol;
  setup.vectorised_loads = vectorised_loads;
  setup.phases_only = phases_only;
  std::atomic<long> rhs{0};
  std::atomic<int> failed{0};
  std::vector<double> max_pitch(static_cast<std::size_t>(threads), 0.0);
  std::shared_ptr<const waves::WaveField> base;
  auto run = [&](int first) {
    for (int i = first; i < members; i += threads) {
      const periscope::SeaCase member =
          ensemble::MemberSea(model, setup, seed, static_cast<std::uint64_t>(i), base);
      const periscope::Evaluation e = periscope::Evaluate(model, member, design, protocol);
      rhs += e.rhs_evaluations;
      if (!e.ok()) ++failed;
      max_pitch[static_cast<std::size_t>(first)] =
          std::max(max_pitch[static_cast<std::size_t>(first)], e.max_abs_theta_deg);
    }
  };
  const double p0 = ProcessSeconds();
  const auto w0 = std::chrono::steady_clock::now();
  base = ensemble::PhaseBaseField(model, setup);  // timed: its table is built by the members
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(run, t);
  for (std::thread& t : pool) t.join();
  WaveEnsembleTiming out;
  out.members = members;
  out.threads = threads;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  out.process_s = ProcessSeconds() - p0;
  out.rhs_per_member = static_cast<double>(rhs.load()) / members;
  out.failed = failed.load();
  for (double p : max_pitch) out.max_pitch_deg = std::max(out.max_pitch_deg, p);
  return out;
}

}  // namespace smc::bench
