#include "pipeline/periscope/sea_score.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/cpu_clock.h"
#include "pipeline/common/number_text.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/compare/reference.h"
#include "pipeline/periscope/joint_calibration.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {
namespace {

double Required(const compare::Reference& r, const std::string& dotted) {
  const compare::Printed p = r.Number(dotted);
  if (!p.present || p.infinite)
    throw std::invalid_argument(r.file() + ": " + dotted + " must be a printed number (the score "
                                "of the sea compares against it).");
  return p.value;
}

std::string TablesText(const std::vector<JointTarget>& targets) {
  std::string s;
  for (const JointTarget& t : targets) s += (s.empty() ? "" : ", ") + std::to_string(t.table);
  return s;
}

bool Inside(double printed, const Spread& s) {
  return s.n > 0 && std::isfinite(printed) && printed >= s.p10 && printed <= s.p90;
}

// One prediction of a table's design in a case: the scales and how they were fitted.
struct Prediction {
  WaveScales scales;
  bool fitted = false;
  std::string predicted_by;
};

void AddDesignCells(const SuboffModel& model, Session& session, const SeaScoreSetup& setup,
                    const SeaCase& unit_sea, const ScoredTable& table, const PrintedInitial& printed,
                    const Prediction& pr, std::vector<SeaCell>* out) {
  SeaCase sea = unit_sea;
  sea.spec.scales = pr.scales;
  const std::vector<SeaCase> members = session.SpreadMembers(model, sea, setup.spread);
  const Design& design = table.designs.at(sea.spec.name);
  const DesignSpread& ds = session.Spread(model, members, design, setup.protocol, table.objective);
  const bool ok = !ds.status.empty() && ds.status[0] == "ok";
  for (const bool rms : {false, true}) {
    SeaCell c;
    c.item = "table" + std::to_string(table.table);
    c.case_name = sea.spec.name;
    c.quantity = rms ? "rms_ft" : "mean_depth_ft";
    c.printed = rms ? printed.rms_ft : printed.mean_depth_ft;
    c.fitted = pr.fitted;
    c.predicted_by = pr.predicted_by;
    c.scales = pr.scales;
    c.failed = !ok;
    c.status = ds.status.empty() ? "not run" : ds.status[0];
    c.spread = rms ? ds.rms_error_ft : ds.mean_depth_ft;
    if (ok) {
      c.reproduced = rms ? ds.members[0].rms_error_ft : ds.members[0].mean_depth_ft;
      if (rms) c.factor = std::max(c.reproduced / c.printed, c.printed / c.reproduced);
      else c.difference = c.reproduced - c.printed;
      c.inside_spread = Inside(c.printed, c.spread);
    }
    out->push_back(c);
  }
}

void AddApproachCells(const SuboffModel& model, Session& session, const SeaScoreSetup& setup,
                      const SeaCase& sea, const PrintedScoreValues& printed,
                      const std::string& predicted_by, std::vector<SeaCell>* out) {
  const ApproachScoreSetup& a = *setup.approach;
  const std::vector<SeaCase> members = session.SpreadMembers(model, sea, setup.spread);
  std::vector<ApproachResult> runs;
  for (const SeaCase& m : members) runs.push_back(RunApproach(model, m, a.design, a.spec));
  struct Quantity {
    const char* name;
    double printed;
    double (*of)(const ApproachResult&);
  };
  const Quantity qs[] = {
      {"mean_depth_ft", printed.approach_mean_depth_ft, [](const ApproachResult& r) { return r.mean_depth_ft; }},
      {"max_trim_deg", printed.approach_max_trim_deg, [](const ApproachResult& r) { return r.max_theta_deg; }},
      {"overshoot_ft", printed.approach_overshoot_ft, [](const ApproachResult& r) { return r.overshoot_ft; }}};
  for (const Quantity& q : qs) {
    SeaCell c;
    c.item = "figure35";
    c.case_name = sea.spec.name;
    c.quantity = q.name;
    c.printed = q.printed;
    c.predicted_by = predicted_by;
    c.scales = sea.spec.scales;
    c.failed = !runs[0].ok;
    c.status = runs[0].ok ? "ok" : runs[0].message;
    std::vector<double> v;
    for (const ApproachResult& r : runs) v.push_back(r.ok ? q.of(r) : NAN);
    c.spread = Summarise(v);
    if (runs[0].ok) {
      c.reproduced = q.of(runs[0]);
      c.difference = c.reproduced - c.printed;
      c.inside_spread = Inside(c.printed, c.spread);
    }
    out->push_back(c);
  }
}

struct CaseWork {
  std::vector<SeaCell> cells;
  CalibrationResult calibration;
  std::vector<std::pair<std::string, CalibrationResult>> folds;
};

CaseWork ScoreCase(const SuboffModel& model, Session& session, const SeaScoreSetup& setup,
                   const Case& spec, const PrintedScoreValues& printed) {
  CaseWork w;
  const SeaCase unit = session.Sea(model, spec);
  const CaseCalibration& cc = setup.calibrations.at(spec.name);
  const CalibrationResult& own = session.CalibrationOf(model, unit, cc);
  w.calibration = own;
  const std::string mode = ToString(cc.mode);
  for (const ScoredTable& t : setup.tables) {
    const PrintedInitial& p = printed.initial.at(t.table).at(spec.name);
    Prediction pr{own.scales, cc.mode == CalibrationMode::kJoint ||
                                  ((cc.mode == CalibrationMode::kPerCase ||
                                    cc.mode == CalibrationMode::kShared) && t.table == 15),
                  mode};
    AddDesignCells(model, session, setup, unit, t, p, pr, &w.cells);
    if (cc.mode != CalibrationMode::kJoint || !setup.cross_validate) continue;
    std::vector<JointTarget> fold;
    for (const JointTarget& j : cc.joint_targets)
      if (j.table != t.table) fold.push_back(j);
    if (fold.empty() || fold.size() == cc.joint_targets.size()) continue;
    const CalibrationResult& f =
        session.JointCalibration(model, unit, fold, cc.protocol, cc.options, cc.joint_options);
    w.folds.emplace_back(spec.name + " without table " + std::to_string(t.table), f);
    AddDesignCells(model, session, setup, unit, t, p,
                   {f.scales, false, "joint fit on Tables " + TablesText(fold)}, &w.cells);
  }
  if (setup.approach && setup.approach->case_name == spec.name) {
    SeaCase sea = unit;
    sea.spec.scales = own.scales;
    AddApproachCells(model, session, setup, sea, printed, mode, &w.cells);
  }
  return w;
}

}  // namespace

PrintedScoreValues PrintedScoreValuesFrom(const compare::Reference& r,
                                          const std::vector<std::string>& cases) {
  PrintedScoreValues v;
  for (int t : {15, 16, 17})
    for (const std::string& c : cases) {
      const std::string base = "table" + std::to_string(t) + ".initial.";
      v.initial[t][c] = {Required(r, base + "mean_depth_ft." + c), Required(r, base + "rms_error_ft." + c)};
    }
  v.approach_mean_depth_ft = Required(r, "figure35.mean_depth_ft");
  v.approach_max_trim_deg = Required(r, "figure35.max_trim_deg");
  v.approach_overshoot_ft = Required(r, "figure35.overshoot_ft");
  return v;
}

std::string SeaScoreSetup::Validate() const {
  if (cases.empty()) return "SeaScoreSetup: no cases.";
  if (const std::string why = spread.Validate(); !why.empty()) return why;
  if (const std::string why = protocol.Validate(); !why.empty()) return why;
  for (const Case& c : cases) {
    if (!calibrations.count(c.name)) return "SeaScoreSetup: no calibration of case " + c.name + ".";
    for (const ScoredTable& t : tables)
      if (!t.designs.count(c.name))
        return "SeaScoreSetup: Table " + std::to_string(t.table) + " has no design of case " + c.name + ".";
  }
  if (approach) {
    bool found = false;
    for (const Case& c : cases) found |= c.name == approach->case_name;
    if (!found) return "SeaScoreSetup: the approach's case " + approach->case_name + " is not in the sea.";
  }
  return "";
}

SeaScore ScoreSea(const SuboffModel& model, Session& session, const SeaScoreSetup& setup,
                  const PrintedScoreValues& printed) {
  if (const std::string why = setup.Validate(); !why.empty()) throw std::invalid_argument(why);
  const double cpu0 = ProcessCpuSeconds();
  SeaScore s;
  s.mode = setup.calibrations.at(setup.cases.front().name).mode;
  s.structure = setup.cases.front().structure.Describe();
  const std::vector<CaseWork> work = ParallelMap(setup.cases, setup.threads, [&](const Case& c) {
    return ScoreCase(model, session, setup, c, printed);
  });
  for (std::size_t i = 0; i < work.size(); ++i) {
    s.cells.insert(s.cells.end(), work[i].cells.begin(), work[i].cells.end());
    s.calibrations[setup.cases[i].name] = work[i].calibration;
    for (const auto& [name, f] : work[i].folds) s.folds[name] = f;
  }
  auto initial_rms = [](const SeaCell& c) { return c.rms() && c.item != "figure35"; };
  auto initial_mean = [](const SeaCell& c) { return !c.rms() && c.item != "figure35"; };
  s.selection = GroupOf(s.cells, [&](const SeaCell& c) {
    return initial_rms(c) && !c.fitted && (c.item == "table16" || c.item == "table17");
  });
  s.rms_fitted = GroupOf(s.cells, [&](const SeaCell& c) { return initial_rms(c) && c.fitted; });
  s.rms_held_out = GroupOf(s.cells, [&](const SeaCell& c) { return initial_rms(c) && !c.fitted; });
  s.mean_fitted = GroupOf(s.cells, [&](const SeaCell& c) { return initial_mean(c) && c.fitted; });
  s.mean_held_out = GroupOf(s.cells, [&](const SeaCell& c) { return initial_mean(c) && !c.fitted; });
  const std::string own = ToString(s.mode);
  s.table15_rms = GroupOf(s.cells, [&](const SeaCell& c) {
    return initial_rms(c) && c.item == "table15" && c.predicted_by == own;
  });
  for (auto [item, group] : {std::pair{"table15", &s.table15_rms_held_out},
                             std::pair{"table16", &s.table16_rms_held_out},
                             std::pair{"table17", &s.table17_rms_held_out}}) {
    const std::string it = item;
    *group = GroupOf(s.cells, [&](const SeaCell& c) { return initial_rms(c) && !c.fitted && c.item == it; });
  }
  s.cpu_s = ProcessCpuSeconds() - cpu0;
  return s;
}

std::string SeaScoreKey(const SuboffModel& model, const SeaScoreSetup& setup,
                        const PrintedScoreValues& printed) {
  std::string k = "sea_score " + ModelKey(model) + "; protocol " + ProtocolKey(setup.protocol) +
                  " spread " + std::to_string(setup.spread.realisations) + " " +
                  std::to_string(setup.spread.seed_stride) + " cv " + (setup.cross_validate ? "1" : "0");
  for (const Case& c : setup.cases) {
    const CaseCalibration& cc = setup.calibrations.at(c.name);
    const SeaCase unit{c, nullptr};
    k += " | " + CaseKey(unit) + " mode " + ToString(cc.mode) + " " +
         CalibrationKey(model, unit, cc.design, cc.protocol, cc.target, cc.options);
    for (const CalibrationPeer& peer : cc.peers)
      k += " peer " + peer.spec.name + " " + DesignKey(peer.design) + " " +
           Num(peer.target.mean_depth_ft, 17) + " " + Num(peer.target.rms_about_mean_ft, 17);
    k += " " + JointCalibrationKey(model, unit, cc.joint_targets, cc.protocol, cc.options, cc.joint_options);
  }
  for (const ScoredTable& t : setup.tables) {
    k += " | table " + std::to_string(t.table) + " " + ToString(t.objective);
    for (const auto& [name, d] : t.designs) k += " " + name + " " + DesignKey(d);
  }
  if (setup.approach) {
    const ApproachSpec& a = setup.approach->spec;
    k += " | approach " + setup.approach->case_name + " " + DesignKey(setup.approach->design);
    for (double v : {a.start_depth_ft, a.target_depth_ft, a.step_time_s, a.t_end_s, a.mean_from_s,
                     a.trim.heavy_klb, a.trim.shift_aft_klb, a.sample_dt_s, a.rtol, a.atol, a.max_step_s})
      k += " " + Num(v, 17);
  }
  k += " | printed";
  for (const auto& [table, cases] : printed.initial)
    for (const auto& [name, p] : cases)
      k += " " + std::to_string(table) + name + " " + Num(p.mean_depth_ft, 17) + " " + Num(p.rms_ft, 17);
  for (double v : {printed.approach_mean_depth_ft, printed.approach_max_trim_deg, printed.approach_overshoot_ft})
    k += " " + Num(v, 17);
  return k;
}

std::string DescribeCell(const SeaCell& c) {
  std::ostringstream o;
  const std::string what = c.item == "figure35" ? "Figure 35" : "Table " + c.item.substr(5);
  const std::string q = c.quantity == "rms_ft"          ? "RMS"
                        : c.quantity == "mean_depth_ft" ? "mean depth"
                        : c.quantity == "max_trim_deg"  ? "largest trim angle"
                                                        : "overshoot";
  const std::string unit = c.quantity == "max_trim_deg" ? " deg" : " ft";
  o << what << " " << c.case_name << " " << q << " ";
  if (c.failed) {
    o << "failed (" << c.status << ")";
    return o.str();
  }
  o << Num(c.reproduced, 4) << unit << " (printed " << Num(c.printed, 4) << ")";
  return o.str();
}

}  // namespace smc::periscope
