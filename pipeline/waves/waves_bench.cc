// Benchmark and summary of the rebuilt wave model (not a test): hull size, the RMS of the
// disturbance accelerations at 55 ft for the four cases, the mean suction, and the time per
// Loads() call against the reference sum. Usage: waves_bench [components] [seed]
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <ctime>

#include "models/model_loader.h"
#include "pipeline/common/units.h"
#include "pipeline/waves/wave_field.h"

namespace {

using smc::waves::WaveField;
using smc::waves::WaveFieldOptions;

void PrintHull(const smc::SuboffModel& model) {
  const auto hull =
      smc::waves::HullProfile::SuboffForHeaveInertia(model.hull, model.disturbance_inertia(0, 0));
  const double rho = model.hull.water_density_slug_ft3;
  std::printf(
      "hull: L = %.2f ft, D = %.2f ft, V = %.0f ft^3, 2 rho V = %.4g slug, "
      "CB %.2f ft aft of the nose (%.3f L), %zu quadrature nodes\n",
      hull.length_ft(), 2.0 * hull.max_radius_ft(), hull.volume_ft3(),
      2.0 * rho * hull.volume_ft3(), hull.x_fwd_ft(), hull.x_fwd_ft() / hull.length_ft(),
      hull.nodes_ft().size());
  std::printf("prismatic coefficient V / (pi R^2 L) = %.4f\n",
              hull.volume_ft3() / (smc::waves::kPi * hull.max_radius_ft() * hull.max_radius_ft() *
                                   hull.length_ft()));
}

// The RMS loads and accelerations at 55 ft over 600 s, and the mean suction, in each case.
void PrintCases(const smc::SuboffModel& model, const WaveFieldOptions& base) {
  std::printf("N = %d, seed = %llu, u = %.4f ft/s, depth 55 ft, theta 0, 600 s at 0.1 s\n",
              base.realisation.components, static_cast<unsigned long long>(base.realisation.seed),
              model.speed_ft_s);
  std::printf("%-4s %-5s %12s %12s %12s %12s %12s %10s\n", "sea", "head", "rms F (klb)",
              "rms M(klbft)", "rms F_d", "rms M_d", "suction klb", "build ms");
  for (int ss : {3, 4}) {
    for (double heading : {smc::waves::kHeadSeasDeg, smc::waves::kBeamSeasDeg}) {
      WaveFieldOptions o = base;
      o.heading_deg = heading;
      const auto t0 = std::chrono::steady_clock::now();
      const WaveField field(model, smc::waves::SeaStateByNumber(ss), o);
      const double build_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      double f2 = 0, m2 = 0, fd2 = 0, md2 = 0, suction = 0;
      const int steps = 6000;
      for (int i = 0; i < steps; ++i) {
        const smc::waves::WaveLoads l = field.Loads(0.1 * i, 55.0, 0.0);
        const Eigen::Vector2d d =
            model.DisturbanceFromLoads(l.force_down_lb, l.moment_bow_up_lb_ft);
        f2 += l.force_down_lb * l.force_down_lb;
        m2 += l.moment_bow_up_lb_ft * l.moment_bow_up_lb_ft;
        fd2 += d(0) * d(0);
        md2 += d(1) * d(1);
        suction += l.suction_up_lb;
      }
      std::printf("SS%-2d %-5s %12.2f %12.1f %12.5f %12.4e %12.2f %10.1f\n", ss,
                  heading == smc::waves::kHeadSeasDeg ? "head" : "beam",
                  std::sqrt(f2 / steps) / 1e3, std::sqrt(m2 / steps) / 1e3, std::sqrt(fd2 / steps),
                  std::sqrt(md2 / steps), suction / steps / 1e3, build_ms);
    }
  }
}

// Process (CPU) time in microseconds, not wall time: the machine is shared.
double CpuMicroseconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e6 * ts.tv_sec + 1e-3 * ts.tv_nsec;
}

// Timing: varying t, depth and pitch so nothing is hoisted out of the loop. A first pass
// builds the table rows the calls need (rows are built on first use); the timed passes then
// compare the vectorised Loads() with the per-component libm sum LoadsReferenceSum().
void PrintTimes(const smc::SuboffModel& model, const WaveFieldOptions& base) {
  const WaveField field(model, smc::waves::SeaStateByNumber(4), base);
  WaveFieldOptions vectorised_options = base;
  vectorised_options.vectorised_loads = true;
  const WaveField vectorised(model, smc::waves::SeaStateByNumber(4), vectorised_options);
  const int calls = 2000000;
  double sink = 0.0;
  auto time_calls = [&](const WaveField& f) {
    const double t0 = CpuMicroseconds();
    for (int i = 0; i < calls; ++i) {
      const double t = 1e-3 * i;
      const smc::waves::WaveLoads l = f.Loads(t, 50.0 + 1e-6 * i, 0.1 * std::sin(1e-4 * i));
      sink += l.force_down_lb + l.moment_bow_up_lb_ft + l.suction_up_lb;
    }
    return (CpuMicroseconds() - t0) / calls;
  };
  auto time_build = [&](const WaveFieldOptions& o) {  // the whole table (every block)
    const double t0 = CpuMicroseconds();
    const WaveField f(model, smc::waves::SeaStateByNumber(4), o);
    for (int m = 0; m < o.table_points; ++m) {
      const double s = -std::sin(o.table_max_pitch_deg * smc::units::kDegToRad) +
                       m * 2.0 * std::sin(o.table_max_pitch_deg * smc::units::kDegToRad) /
                           (o.table_points - 1);
      sink += f.Loads(0.0, 50.0, std::asin(std::min(1.0, std::max(-1.0, s)))).suction_up_lb;
    }
    return (CpuMicroseconds() - t0) / 1e3;
  };
  const double first_us = time_calls(field);  // builds the table blocks of |theta| <= 5.7 deg
  const double us = time_calls(field);
  time_calls(vectorised);
  const double vec_us = time_calls(vectorised);
  const double build_ms = time_build(base), vec_build_ms = time_build(vectorised_options);
  const int qcalls = 20000;
  const double q0 = CpuMicroseconds();
  for (int i = 0; i < qcalls; ++i) sink += field.LoadsByQuadrature(1e-3 * i, 50.0, 0.05).force_down_lb;
  const double qus = CpuMicroseconds() - q0;
  std::printf(
      "CPU time per Loads() call (N = %d): libm %.3f us (first pass, building the table blocks "
      "of |theta| <= 5.7 deg: %.3f us), vectorised %.3f us; LoadsByQuadrature(): %.1f us\n"
      "CPU time of the whole table (%d rows): libm %.1f ms, vectorised %.1f ms (checksum %g)\n",
      base.realisation.components, us, first_us, vec_us, qus / qcalls, base.table_points,
      build_ms, vec_build_ms, sink);
}

}  // namespace

int main(int argc, char** argv) {
  const smc::SuboffModel model =
      smc::LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  WaveFieldOptions base;
  if (argc > 1) base.realisation.components = std::atoi(argv[1]);
  if (argc > 2) base.realisation.seed = std::strtoull(argv[2], nullptr, 10);
  PrintHull(model);
  PrintCases(model, base);
  PrintTimes(model, base);
  return 0;
}
