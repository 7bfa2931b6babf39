#pragma once
// Realisation spread: how much the statistics of Tables 15-17 depend on the one random-phase
// realisation of the sea a case is optimised in (docs/rebuilt.md leaves the thesis's sea
// open; a 300-s window of an irregular sea is a sample, not an expectation).
//
// The ensemble of a case: member j = 0 .. M-1 is the case with seed s + j * seed_stride (s the
// case's own seed), the same N, band and calibrated scales; member 0 IS the case's shared
// realisation (the one calibrated on and optimised in), members 1 .. M-1 are out of sample.
// Each design is evaluated in every member with the same protocol, so designs are compared
// member by member (paired): the ratio rms(B) / rms(A) per member isolates the effect of the
// design from that of the sea.
//
// Statistics over the members whose run succeeded: mean, sample standard deviation (n - 1),
// minimum, maximum, and the 10th / 90th percentiles by linear interpolation between order
// statistics (p = 0.1 (n - 1) etc. on the sorted values). A failed member is counted, never
// averaged.
#include <cstdint>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/optimise_design.h"

namespace smc::periscope {

struct SpreadOptions {
  int realisations = 16;            // M in [2, 256] (member 0 = the case's realisation)
  std::uint64_t seed_stride = 1000;  // >= 1
  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "SpreadOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("realisations", &realisations,
             Check([&] { return realisations >= 2 && realisations <= 256; },
                   "an integer in [2, 256] (member 0 is the case's own realisation)"));
    a->Visit("seed_stride", &seed_stride, Check([&] { return seed_stride >= 1; }, "a positive integer"));
  }
};

// The M member cases of `spec` (see above).
std::vector<Case> EnsembleMembers(const Case& spec, const SpreadOptions& options);

struct Spread {
  int n = 0;  // finite values summarised
  double mean = 0.0, sd = 0.0, min = 0.0, p10 = 0.0, p90 = 0.0, max = 0.0;  // NaN when n == 0
};
// Summary of the finite entries of `values` (sd NaN when n < 2).
Spread Summarise(const std::vector<double>& values);

struct DesignSpread {
  std::vector<ErrorMetrics> members;  // per member, NaN when its run failed
  std::vector<std::string> status;    // per member: "ok" or the evaluation status and message
  int failed = 0;
  Spread mean_depth_ft, rms_error_ft, max_error_ft;
};

// The design in every member (members[j].spec.scales are used as given). Deterministic: each
// member is an independent Evaluate, in member order.
DesignSpread EvaluateSpread(const SuboffModel& model, const std::vector<SeaCase>& members,
                            const Design& design, const Protocol& protocol, ObjectiveKind objective);

// The members with their wave fields, and EvaluateSpread once per key: Session (session.h).

// rms(b) / rms(a) member by member (a and b from the same members, in the same order), NaN
// where either run failed; throws std::invalid_argument when their sizes differ.
std::vector<double> PairedRmsRatios(const DesignSpread& a, const DesignSpread& b);
// Summarise(PairedRmsRatios(a, b)): over the members where both ran.
Spread PairedRmsRatio(const DesignSpread& a, const DesignSpread& b);

// Where a value lies against a spread (kNotComparable when n == 0 or the value is not finite).
enum class Placement { kNotComparable, kBelowMinimum, kMinimumToP10, kP10ToP90, kP90ToMaximum, kAboveMaximum };
Placement Place(double value, const Spread& s);
// "not comparable", "below the minimum", "between the minimum and the 10th percentile",
// "between the 10th and 90th percentiles", "between the 90th percentile and the maximum",
// "above the maximum".
const char* ToString(Placement placement);
// ToString(Place(value, s)).
std::string Locate(double value, const Spread& s);

}  // namespace smc::periscope
