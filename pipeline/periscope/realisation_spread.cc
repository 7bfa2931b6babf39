#include "pipeline/periscope/realisation_spread.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace smc::periscope {

std::string SpreadOptions::Validate() const { return schema::Validate(*this); }

std::vector<Case> EnsembleMembers(const Case& spec, const SpreadOptions& options) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  std::vector<Case> out;
  for (int j = 0; j < options.realisations; ++j) {
    Case c = spec;
    c.realisation.seed = spec.realisation.seed + static_cast<std::uint64_t>(j) * options.seed_stride;
    out.push_back(c);
  }
  return out;
}

Spread Summarise(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Spread s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.sd = s.min = s.p10 = s.p90 = s.max = NAN;
    return s;
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : NAN;
  s.min = v.front();
  s.max = v.back();
  auto pct = [&](double p) {
    const double r = p * (s.n - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(r));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (r - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.p10 = pct(0.1);
  s.p90 = pct(0.9);
  return s;
}

DesignSpread EvaluateSpread(const SuboffModel& model, const std::vector<SeaCase>& members,
                            const Design& design, const Protocol& protocol,
                            ObjectiveKind objective) {
  DesignSpread out;
  std::vector<double> mean, rms, max;
  for (const SeaCase& m : members) {
    const Evaluation e = Evaluate(model, m, design, protocol, false);
    const ErrorMetrics em = Score(e, objective);
    out.members.push_back(em);
    out.status.push_back(e.ok() ? "ok" : std::string(ToString(e.status)) + ": " + e.message);
    if (!e.ok()) ++out.failed;
    mean.push_back(em.mean_depth_ft);
    rms.push_back(em.rms_error_ft);
    max.push_back(em.max_error_ft);
  }
  out.mean_depth_ft = Summarise(mean);
  out.rms_error_ft = Summarise(rms);
  out.max_error_ft = Summarise(max);
  return out;
}

std::vector<double> PairedRmsRatios(const DesignSpread& a, const DesignSpread& b) {
  if (a.members.size() != b.members.size())
    throw std::invalid_argument("PairedRmsRatio: the two spreads have " +
                                std::to_string(a.members.size()) + " and " +
                                std::to_string(b.members.size()) + " members");
  std::vector<double> r;
  for (std::size_t j = 0; j < a.members.size(); ++j) {
    const double x = a.members[j].rms_error_ft, y = b.members[j].rms_error_ft;
    r.push_back(std::isfinite(x) && std::isfinite(y) && x > 0 ? y / x : NAN);
  }
  return r;
}

Spread PairedRmsRatio(const DesignSpread& a, const DesignSpread& b) {
  return Summarise(PairedRmsRatios(a, b));
}

Placement Place(double value, const Spread& s) {
  if (s.n == 0 || !std::isfinite(value)) return Placement::kNotComparable;
  if (value < s.min) return Placement::kBelowMinimum;
  if (value > s.max) return Placement::kAboveMaximum;
  if (value < s.p10) return Placement::kMinimumToP10;
  if (value > s.p90) return Placement::kP90ToMaximum;
  return Placement::kP10ToP90;
}

const char* ToString(Placement placement) {
  switch (placement) {
    case Placement::kNotComparable: return "not comparable";
    case Placement::kBelowMinimum: return "below the minimum";
    case Placement::kMinimumToP10: return "between the minimum and the 10th percentile";
    case Placement::kP10ToP90: return "between the 10th and 90th percentiles";
    case Placement::kP90ToMaximum: return "between the 90th percentile and the maximum";
    case Placement::kAboveMaximum: return "above the maximum";
  }
  return "not comparable";
}

std::string Locate(double value, const Spread& s) { return ToString(Place(value, s)); }

}  // namespace smc::periscope
