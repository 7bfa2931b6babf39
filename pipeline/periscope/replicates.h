#pragma once
// Replicate searches (docs/periscope_depth.md): which protocol of the search could have
// produced a printed ratio "optimised RMS / initial RMS" of Tables 15-17.
//
// One replicate r of a case is one whole optimisation of the table's initial design, in the
// case's calibrated sea, with its own stream of realisations: stream seed s_r = ReplicateSeed(s, r)
// (s the case's seed; s_0 = s, so replicate 0 under `fixed` IS the table's own optimisation and is
// shared with it through the Session, session.h). Under each protocol (optimise_design.h):
//   fixed   every evaluation in realisation s_r: selection in one fixed sea per replicate (the
//           control);
//   redraw  evaluation k in realisation EvaluationSeed(s_r, k): evaluation 0 (the initial design)
//           in s_r, every later one a fresh draw, as if the thesis drew a new sea per simulation.
// The thesis-style result of one search: the initial design's first draw (evaluation 0), the
// best RMS seen over the feasible evaluations and its design, the scaled distance of that design
// from the initial one (sqrt(sum ((x_i - x0_i) / scale_i)^2), the optimiser's own scales), the
// evaluations used, and ratio = best seen / first draw.
//
// The distribution over the R replicates of a protocol: Summarise of the ratios and of the
// evaluations, and the percentile of the printed ratio, 100 (#{ratio < p} + #{ratio == p} / 2) / n
// over the n replicates whose search ran (mid-rank; 0 or 100 when it lies outside them all). A
// percentile from n replicates resolves steps of 100 / n: a printed ratio in a far tail rests on
// the few replicates beside it.
//
// Deterministic: every replicate is a pure function of (case, s_r, protocol, setup); they run in
// parallel (ParallelMap) and give the same numbers on any thread count.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"

namespace smc::periscope {

class Session;  // session.h

struct ReplicateOptions {
  int replicates = 0;  // R per case and protocol; 0: no study
  std::vector<SeaPerEvaluation> protocols = {SeaPerEvaluation::kFixed, SeaPerEvaluation::kRedraw};
  int threads = 2;     // searches in parallel (results do not depend on it)
  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON. In a
  // scenario `replicates` is the key `count`, and the thread count the optimisation's.
  static constexpr const char* kSchemaName = "ReplicateOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("replicates", &replicates,
             Check([&] { return replicates >= 0 && replicates <= 4096; }, "an integer in [0, 4096]"));
    a->ChoiceList("protocols", &protocols,
                  {{SeaPerEvaluation::kFixed, "fixed"}, {SeaPerEvaluation::kRedraw, "redraw"}},
                  Check([&] { return !protocols.empty(); }, "a list of fixed and/or redraw"));
    a->Visit("threads", &threads, schema::kNotInKey | schema::kDerived,
             Check([&] { return threads >= 1 && threads <= 64; }, "an integer in [1, 64]"));
  }
};

// s for r = 0, otherwise a splitmix64 mix of (s, r) distinct from every EvaluationSeed(s, k).
std::uint64_t ReplicateSeed(std::uint64_t case_seed, int replicate);

struct ReplicateSearch {
  SeaPerEvaluation protocol = SeaPerEvaluation::kFixed;
  int replicate = 0;
  std::uint64_t stream_seed = 0;
  bool ok = false;               // the first draw ran and a feasible evaluation was seen
  double first_draw_rms_ft = 0.0;
  double best_seen_rms_ft = 0.0;
  double ratio = 0.0;            // best seen / first draw (NaN unless ok)
  double scaled_distance = 0.0;  // of the best-seen design from the initial one
  int evaluations = 0;
  int best_seen_index = -1;
  std::uint64_t best_seen_seed = 0;
  std::vector<double> best_seen_x;
  std::string status;            // the optimiser's status
};

struct ProtocolDistribution {
  SeaPerEvaluation protocol = SeaPerEvaluation::kFixed;
  std::vector<ReplicateSearch> searches;  // r = 0 .. R-1
  Spread ratio, evaluations, scaled_distance;
};

struct ReplicateStudy {
  std::string case_name;
  std::string optimiser;                      // cobyla | sqp
  std::vector<ProtocolDistribution> protocols;  // in ReplicateOptions::protocols order
};

// Percentile (0-100, mid-rank as above) of `value` among the finite `samples`; NaN when there are
// none or value is not finite.
double PercentileOf(double value, const std::vector<double>& samples);

// The ratios of a distribution, replicate order.
std::vector<double> Ratios(const ProtocolDistribution& d);

// One replicate search (see above). `sea` is the case's calibrated sea (field set); replicate 0
// is the session's optimisation (Session::Optimisation), shared with the table; a replicate
// r >= 1 the session holds already (Session::PreloadReplicates: saved by `smc_repro replicates
// --shard`) is taken as saved, not searched again.
ReplicateSearch RunReplicate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                             const OptimisationSetup& setup, SeaPerEvaluation protocol, int replicate,
                             Session& session);

// The text of every input of replicate `replicate` >= 1 under `protocol`: ModelKey and the
// OptimisationKey of its stream (the case's sea with seed ReplicateSeed(s, r), the protocol in the
// setup). A saved replicate (shard files, Session::PreloadReplicates) is found by it.
std::string ReplicateKey(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                         const OptimisationSetup& setup, SeaPerEvaluation protocol, int replicate);

// Every replicate of every protocol of one case (options.threads in parallel); throws
// std::invalid_argument when the options are invalid. Session::Replicates keeps it per key
// (ModelKey, case, setup, ReplicateOptionsKey), so Tables 15-17 and Table 18 share it.
ReplicateStudy RunReplicateStudy(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                                 const OptimisationSetup& setup, const ReplicateOptions& options,
                                 Session& session);
std::string ReplicateOptionsKey(const ReplicateOptions& options);

// Where a printed ratio lies against a distribution, in words: "at the 37th percentile (inside
// the middle 90 % of the R replicates)", "below every one of the R replicates", and so on.
std::string PlaceInWords(double printed_ratio, const ProtocolDistribution& d);

// The protocol that places the printed ratio nearest the middle of its distribution (the
// percentile closest to 50), or "none" when the ratio lies outside every replicate of every
// protocol. `middle` says whether that protocol has it inside its middle 90 %.
struct Verdict {
  std::string protocol = "none";
  double percentile = 0.0;
  bool middle = false;
};
Verdict BestPlacing(double printed_ratio, const ReplicateStudy& study);

// Out of sample (docs/periscope_depth.md): the best-seen design of a `redraw` search re-evaluated in the
// M realisations of a realisation spread (realisation_spread.h), paired with the initial design in
// the same realisations at the reporting protocol:
//   ratios[j]        RMS(best seen, realisation j) / RMS(initial, realisation j)  (NaN: a run failed)
//   ratio            Summarise(ratios)
//   lower            realisations where the best-seen design has the lower RMS, of `paired` where
//                    both ran
//   in_search_ratio  the search's thesis-style ratio best seen / first draw
//   surviving_gain   (1 - ratio.mean) / (1 - in_search_ratio): the share of the in-search gain that
//                    survives out of sample (1: all of it; 0 or below: none; NaN without a gain)
struct OutOfSample {
  bool ok = false;  // the search found a best-seen design and some realisation paired
  int replicate = 0;
  std::uint64_t stream_seed = 0;
  double in_search_ratio = 0.0;
  std::vector<double> ratios;
  Spread ratio;
  int lower = 0, paired = 0;
  double surviving_gain = 0.0;
};

// The best-seen design of `search` (its best_seen_x on `initial`'s scheme), or nullopt when the
// search saw no feasible evaluation.
std::optional<Design> BestSeenDesign(const ReplicateSearch& search, const Design& initial);

// The numbers above from the two designs' spreads over the same realisations.
OutOfSample BestSeenOutOfSample(const ReplicateSearch& search, const DesignSpread& initial,
                                const DesignSpread& best_seen);

}  // namespace smc::periscope
