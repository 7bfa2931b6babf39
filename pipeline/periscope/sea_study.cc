#include "pipeline/periscope/sea_study.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "pipeline/common/cpu_clock.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {
namespace {

int FittedScales(CalibrationMode m, std::size_t cases) {
  switch (m) {
    case CalibrationMode::kNone: return 0;
    case CalibrationMode::kShared: return 2;
    case CalibrationMode::kPerCase:
    case CalibrationMode::kJoint: return static_cast<int>(2 * cases);
  }
  return 0;
}

// Candidate a before b (docs/sea_study.md, "The selection rule"); NaN scores last.
bool RanksBefore(const RankedSea& a, const RankedSea& b, std::size_t cases) {
  const double fa = a.ranking_factor, fb = b.ranking_factor;
  if (std::isnan(fa) != std::isnan(fb)) return !std::isnan(fa);
  if (!std::isnan(fa) && std::abs(fa - fb) > 0.02 * std::min(fa, fb)) return fa < fb;
  if (a.score.selection.misses != b.score.selection.misses)
    return a.score.selection.misses < b.score.selection.misses;
  const int sa = FittedScales(a.candidate.mode, cases), sb = FittedScales(b.candidate.mode, cases);
  if (sa != sb) return sa < sb;
  return fa < fb;
}

// Ranks by one table's cells alone: the rank of every entry (1-based), by index into `seas`.
std::vector<int> RanksBy(const std::vector<RankedSea>& seas, const std::string& item) {
  std::vector<std::size_t> order(seas.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<double> f(seas.size());
  for (std::size_t i = 0; i < seas.size(); ++i) f[i] = RankingFactor(seas[i].score.cells, {item});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    if (std::isnan(f[x]) != std::isnan(f[y])) return !std::isnan(f[x]);
    return f[x] < f[y];
  });
  std::vector<int> rank(seas.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int>(r + 1);
  return rank;
}

}  // namespace

std::string SeaCandidate::Label() const { return hypothesis + " / " + ToString(mode); }

double RankingFactor(const std::vector<SeaCell>& cells, const std::vector<std::string>& items) {
  double log_sum = 0.0;
  int n = 0;
  for (const SeaCell& c : cells) {
    if (!c.rms() || c.fitted || std::find(items.begin(), items.end(), c.item) == items.end()) continue;
    log_sum += c.failed ? std::log(kFailedRunFactor) : std::log(c.factor);
    ++n;
  }
  return n ? std::exp(log_sum / n) : NAN;
}

SeaStudy RunSeaStudy(const SuboffModel& model, Session& session, const SeaStudySetup& setup,
                     const PrintedScoreValues& printed) {
  if (setup.candidates.empty()) throw std::invalid_argument("RunSeaStudy: no candidates.");
  if (const std::string why = setup.base.Validate(); !why.empty()) throw std::invalid_argument(why);
  const double cpu0 = ProcessCpuSeconds();
  SeaStudy study;
  std::set<std::string> structures;
  for (const SeaCandidate& cand : setup.candidates) {
    SeaScoreSetup s = setup.base;
    for (Case& c : s.cases) c.structure = cand.structure;
    for (auto& [name, cc] : s.calibrations) {
      cc.mode = cand.mode;
      cc.peers.clear();
      if (cand.mode == CalibrationMode::kShared)
        for (const Case& k : s.cases) {
          const CaseCalibration& kc = setup.base.calibrations.at(k.name);
          cc.peers.push_back({k, kc.design, kc.target});
        }
    }
    s.cross_validate = cand.mode == CalibrationMode::kJoint;
    RankedSea r;
    r.candidate = cand;
    r.score = ScoreSea(model, session, s, printed);
    r.ranking_factor = RankingFactor(r.score.cells, {"table16", "table17"});
    study.seas.push_back(std::move(r));
    if (!cand.structure.IsBaseline()) structures.insert(cand.structure.Describe());
  }
  const std::vector<int> by16 = RanksBy(study.seas, "table16");
  const std::vector<int> by17 = RanksBy(study.seas, "table17");
  for (std::size_t i = 0; i < study.seas.size(); ++i) {
    study.seas[i].rank_by_table16 = by16[i];
    study.seas[i].rank_by_table17 = by17[i];
  }
  const std::size_t cases = setup.base.cases.size();
  // By the score first (a strict order), then the tie-breaks between neighbours within 2 %
  // (RanksBefore is not transitive, so it orders adjacent pairs, never a whole sort).
  std::stable_sort(study.seas.begin(), study.seas.end(), [](const RankedSea& a, const RankedSea& b) {
    if (std::isnan(a.ranking_factor) != std::isnan(b.ranking_factor)) return !std::isnan(a.ranking_factor);
    return a.ranking_factor < b.ranking_factor;
  });
  for (std::size_t pass = 0, swapped = 1; swapped && pass < study.seas.size(); ++pass) {
    swapped = 0;
    for (std::size_t i = 0; i + 1 < study.seas.size(); ++i)
      if (RanksBefore(study.seas[i + 1], study.seas[i], cases) &&
          !RanksBefore(study.seas[i], study.seas[i + 1], cases)) {
        std::swap(study.seas[i], study.seas[i + 1]);
        swapped = 1;
      }
  }
  for (std::size_t i = 0; i < study.seas.size(); ++i) study.seas[i].rank = static_cast<int>(i + 1);
  study.tried = static_cast<int>(study.seas.size());
  study.hypotheses = static_cast<int>(structures.size());
  study.cpu_s = ProcessCpuSeconds() - cpu0;
  return study;
}

}  // namespace smc::periscope
