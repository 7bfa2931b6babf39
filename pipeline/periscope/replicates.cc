#include "pipeline/periscope/replicates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pipeline/common/not_a_number.h"
#include "pipeline/common/number_text.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {
namespace {

double ScaledDistance(const std::vector<opt::Variable>& vars, const std::vector<double>& x) {
  double d = 0.0;
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) {
    const double z = (x[i] - vars[i].initial) / vars[i].scale;
    d += z * z;
  }
  return std::sqrt(d);
}

ReplicateSearch FromOptimum(const OptimisedDesign& od, SeaPerEvaluation protocol, int replicate,
                            std::uint64_t stream_seed) {
  ReplicateSearch r;
  r.protocol = protocol;
  r.replicate = replicate;
  r.stream_seed = stream_seed;
  r.evaluations = static_cast<int>(od.trace.size());
  r.status = od.optimiser.nlopt_status;
  r.first_draw_rms_ft = od.trace.empty() ? kNaN : od.trace.front().rms_error_ft;
  r.best_seen_index = od.best_seen;
  if (od.best_seen >= 0) {
    const TraceEntry& b = od.trace[od.best_seen];
    r.best_seen_rms_ft = b.rms_error_ft;
    r.best_seen_seed = b.seed;
    r.best_seen_x = b.x;
    r.scaled_distance = ScaledDistance(od.variables, b.x);
  } else {
    r.best_seen_rms_ft = kNaN;
    r.scaled_distance = kNaN;
  }
  r.ok = std::isfinite(r.first_draw_rms_ft) && r.first_draw_rms_ft > 0 && std::isfinite(r.best_seen_rms_ft);
  r.ratio = r.ok ? r.best_seen_rms_ft / r.first_draw_rms_ft : kNaN;
  return r;
}

}  // namespace

std::string ReplicateOptions::Validate() const { return schema::Validate(*this); }

std::uint64_t ReplicateSeed(std::uint64_t case_seed, int replicate) {
  if (replicate == 0) return case_seed;
  // A stream of its own: EvaluationSeed's mix of a salted seed (never equal to case_seed's own
  // evaluation seeds but by a 2^-64 chance).
  return EvaluationSeed(case_seed ^ 0xD1B54A32D192ED03ull, replicate);
}

double PercentileOf(double value, const std::vector<double>& samples) {
  if (!std::isfinite(value)) return kNaN;
  int n = 0, below = 0, equal = 0;
  for (double s : samples) {
    if (!std::isfinite(s)) continue;
    ++n;
    below += s < value;
    equal += s == value;
  }
  if (n == 0) return kNaN;
  return 100.0 * (below + 0.5 * equal) / n;
}

std::vector<double> Ratios(const ProtocolDistribution& d) {
  std::vector<double> v;
  for (const ReplicateSearch& s : d.searches) v.push_back(s.ratio);
  return v;
}

std::string ReplicateOptionsKey(const ReplicateOptions& o) { return schema::Key(o); }

namespace {

// The replicate's own setup and stream (the sea with its stream seed; the field is rebuilt).
OptimisationSetup ReplicateSetup(const OptimisationSetup& setup, SeaPerEvaluation protocol) {
  OptimisationSetup s = setup;
  s.sea_per_evaluation = protocol;
  s.label.clear();
  return s;
}

SeaCase ReplicateStream(const SeaCase& sea, int replicate) {
  SeaCase stream = sea;
  stream.spec.realisation.seed = ReplicateSeed(sea.spec.realisation.seed, replicate);
  return stream;
}

}  // namespace

std::string ReplicateKey(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                         const OptimisationSetup& setup, SeaPerEvaluation protocol, int replicate) {
  return "replicate " + std::to_string(replicate) + " " + ModelKey(model) + "; " +
         OptimisationKey(ReplicateStream(sea, replicate), initial, ReplicateSetup(setup, protocol));
}

ReplicateSearch RunReplicate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                             const OptimisationSetup& setup, SeaPerEvaluation protocol, int replicate,
                             Session& session) {
  const OptimisationSetup s = ReplicateSetup(setup, protocol);
  SeaCase stream = ReplicateStream(sea, replicate);
  if (replicate == 0) {  // the table's own search (fixed) or its redraw twin: the session's
    const OptimisedDesign& od = session.Optimisation(model, stream, initial, s);
    return FromOptimum(od, protocol, replicate, stream.spec.realisation.seed);
  }
  // r >= 1: saved by a shard (PreloadReplicates), else in the session's store, else searched.
  const std::string key = ReplicateKey(model, sea, initial, setup, protocol, replicate);
  if (auto saved = session.PreloadedReplicate(key)) return *saved;
  return StoredOr<ReplicateSearch>(session.store(), key, [&] {
    stream.field = BuildWaveField(model, stream.spec);
    const OptimisedDesign od = OptimiseDesign(model, stream, initial, s);
    return FromOptimum(od, protocol, replicate, stream.spec.realisation.seed);
  });
}

ReplicateStudy RunReplicateStudy(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                                 const OptimisationSetup& setup, const ReplicateOptions& options,
                                 Session& session) {
  {
    if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
    std::vector<std::pair<SeaPerEvaluation, int>> jobs;
    for (SeaPerEvaluation p : options.protocols)
      for (int r = 0; r < options.replicates; ++r) jobs.push_back({p, r});
    const std::vector<ReplicateSearch> all =
        ParallelMap(jobs, options.threads, [&](const std::pair<SeaPerEvaluation, int>& j) {
          return RunReplicate(model, sea, initial, setup, j.first, j.second, session);
        });
    ReplicateStudy study;
    study.case_name = sea.spec.name;
    study.optimiser = opt::ToString(setup.options.algorithm);
    for (SeaPerEvaluation p : options.protocols) {
      ProtocolDistribution d;
      d.protocol = p;
      std::vector<double> evals, dist;
      for (const ReplicateSearch& s : all)
        if (s.protocol == p) {
          d.searches.push_back(s);
          evals.push_back(s.evaluations);
          dist.push_back(s.scaled_distance);
        }
      d.ratio = Summarise(Ratios(d));
      d.evaluations = Summarise(evals);
      d.scaled_distance = Summarise(dist);
      study.protocols.push_back(std::move(d));
    }
    return study;
  }
}

std::string PlaceInWords(double printed, const ProtocolDistribution& d) {
  const std::vector<double> r = Ratios(d);
  const double pct = PercentileOf(printed, r);
  const int n = d.ratio.n;
  if (!std::isfinite(pct)) return "cannot be placed (no replicate search of this protocol ran)";
  const std::string of = " of the " + std::to_string(n) + " replicate" + (n == 1 ? "" : "s");
  if (printed < d.ratio.min) return "below every one" + of + " (percentile 0)";
  if (printed > d.ratio.max) return "above every one" + of + " (percentile 100)";
  const bool middle = pct >= 5.0 && pct <= 95.0;
  return "at percentile " + Fixed(pct, 0) + of + (middle ? " (inside their middle 90 %)" : " (in a tail)");
}

Verdict BestPlacing(double printed, const ReplicateStudy& study) {
  Verdict v;
  double best = std::numeric_limits<double>::infinity();
  for (const ProtocolDistribution& d : study.protocols) {
    if (d.ratio.n == 0 || !(printed >= d.ratio.min && printed <= d.ratio.max)) continue;
    const double pct = PercentileOf(printed, Ratios(d));
    if (std::abs(pct - 50.0) < best) {
      best = std::abs(pct - 50.0);
      v.protocol = ToString(d.protocol);
      v.percentile = pct;
      v.middle = pct >= 5.0 && pct <= 95.0;
    }
  }
  return v;
}

std::optional<Design> BestSeenDesign(const ReplicateSearch& search, const Design& initial) {
  if (!search.ok || search.best_seen_x.size() != VariableNames(initial.scheme).size()) return std::nullopt;
  return FromVector(initial, search.best_seen_x);
}

OutOfSample BestSeenOutOfSample(const ReplicateSearch& search, const DesignSpread& initial,
                                const DesignSpread& best_seen) {
  OutOfSample o;
  o.replicate = search.replicate;
  o.stream_seed = search.stream_seed;
  o.in_search_ratio = search.ok ? search.ratio : NAN;
  o.ratios = PairedRmsRatios(initial, best_seen);
  for (double r : o.ratios) {
    if (!std::isfinite(r)) continue;
    ++o.paired;
    o.lower += r < 1.0;
  }
  o.ratio = Summarise(o.ratios);
  const double gain = 1.0 - o.in_search_ratio;
  o.surviving_gain = std::isfinite(gain) && gain > 0 && o.ratio.n > 0 ? (1.0 - o.ratio.mean) / gain : NAN;
  o.ok = search.ok && o.paired > 0;
  return o;
}

}  // namespace smc::periscope
