#pragma once
// The sea study (issue 20, items 2, 3 and 6; the rule is docs/sea_study.md): every candidate sea,
// a structure (sea_structure.h: the baseline or one hypothesis) under a calibration (none,
// shared, per_case, joint), scored by ScoreSea (sea_score.h) on the same cells, and ranked by the
// held-out geometric-mean factor over the initial RMS of Tables 16 and 17 (joint: from its
// leave-one-table-out folds). Ties within 2 % of the score: fewer misses (held-out cells outside
// the realisation band), then fewer fitted scales (none 0, shared 2, per_case and joint 8).
// A held-out run that fails counts as a factor of kFailedRunFactor in the ranking score (it is
// reported as failed, never as a number).
//
// Honesty of the choice (item 6): the winner's factor on the Table 16 cells alone and on the
// Table 17 cells alone, and the rank it has when either table alone ranks the candidates.
#include <string>
#include <vector>

#include "pipeline/periscope/sea_score.h"

namespace smc::periscope {

inline constexpr double kFailedRunFactor = 10.0;

struct SeaCandidate {
  std::string hypothesis;  // "baseline", "H1", ...
  SeaStructure structure;
  CalibrationMode mode = CalibrationMode::kNone;
  // false: added after held-out scores were seen (the report labels it so).
  bool declared_before_scoring = true;
  std::string Label() const;  // "H2 / joint"
};

struct SeaStudySetup {
  // The sea's cases, their calibration inputs (any mode: the study sets each candidate's), the
  // scored tables, protocol, spread, approach and threads (sea_score.h).
  SeaScoreSetup base;
  std::vector<SeaCandidate> candidates;
};

struct RankedSea {
  SeaCandidate candidate;
  SeaScore score;
  double ranking_factor = NAN;  // the selection group with failed runs at kFailedRunFactor
  int rank = 0;                 // 1 = chosen
  int rank_by_table16 = 0, rank_by_table17 = 0;  // each table's held-out cells alone
};

struct SeaStudy {
  std::vector<RankedSea> seas;  // in rank order
  int tried = 0;                // candidates scored
  int hypotheses = 0;           // distinct structures other than the baseline
  double cpu_s = 0.0;
};

// Scores every candidate (in the order given; the session caches what candidates share) and
// ranks them. Throws std::invalid_argument when the setup is invalid or has no candidates.
SeaStudy RunSeaStudy(const SuboffModel& model, Session& session, const SeaStudySetup& setup,
                     const PrintedScoreValues& printed);

// The ranking score: the geometric mean of the factors of the held-out initial RMS cells of the
// given items ("table16", "table17"), failed runs at kFailedRunFactor; NaN when there are none.
double RankingFactor(const std::vector<SeaCell>& cells, const std::vector<std::string>& items);

}  // namespace smc::periscope
