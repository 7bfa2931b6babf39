// Milliseconds per evaluation and scheme, and the initial-design metrics per case (not a
// test). Usage: periscope_bench [components] [rtol] [t_end] [max_step]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "models/model_loader.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"

using namespace smc::periscope;

int main(int argc, char** argv) {
  const smc::SuboffModel model =
      smc::LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  smc::waves::RealisationOptions ro;
  ro.components = argc > 1 ? std::atoi(argv[1]) : 32;
  Protocol pr;
  if (argc > 2) pr.rtol = std::atof(argv[2]);
  if (argc > 3) pr.t_end_s = std::atof(argv[3]);
  if (argc > 4) pr.max_step_s = std::atof(argv[4]);
  std::printf("N = %d, rtol = %g, t_end = %g, settle = %g, max_step = %g\n", ro.components,
              pr.rtol, pr.t_end_s, pr.settle_s, pr.max_step_s);
  for (const Case& c : ChapterCases(ro, 1)) {
    const SeaCase sea = MakeSeaCase(model, c);
    for (Scheme s : {Scheme::kSmcBasic, Scheme::kSmcFeedforward, Scheme::kSmcIntegral,
                     Scheme::kFullState, Scheme::kFullStateFeedforward,
                     Scheme::kFullStateIntegral}) {
      const Design d = InitialDesign(s);
      const int reps = 5;
      Evaluation e;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < reps; ++i) e = Evaluate(model, sea, d, pr);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count() / reps;
      std::printf("%-9s %-23s %-8s %7.2f ms  rhs %6ld  mean %7.3f rms_m %6.3f rms_c %6.3f "
                  "max_m %6.3f max_c %6.3f  theta %5.2f deg  eig %.4f\n",
                  c.name.c_str(), ToString(s), ToString(e.status), ms, e.rhs_evaluations,
                  e.metrics.mean_depth_ft, e.metrics.rms_about_mean_ft,
                  e.metrics.rms_about_command_ft, e.metrics.max_abs_about_mean_ft,
                  e.metrics.max_abs_about_command_ft, e.max_abs_theta_deg, e.max_real_eigenvalue);
      if (!e.ok()) std::printf("   %s\n", e.message.c_str());
    }
  }
}
