// A re-derived law against the printed one (law_comparison.h).
#include "pipeline/design/law_comparison.h"

#include <algorithm>

namespace smc::design {
namespace {

using compare::Printed;

PrintedMatrix TransposePrinted(const PrintedMatrix& a) {
  PrintedMatrix t(a.empty() ? 0 : a[0].size(), std::vector<Printed>(a.size()));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < a[i].size(); ++j) t[j][i] = a[i][j];
  return t;
}

// One printed row as a 1 x n matrix.
PrintedMatrix RowMatrix(const YAML::Node& row) {
  std::vector<Printed> r;
  for (const auto& c : row) r.push_back(compare::Reference::Parse(c));
  return {r};
}

// control_laws.NAME: S^T (or its one row S), K (a matrix or one row), and Ks when printed.
PrintedLaw LoadControlLaw(const compare::Reference& ref, const std::string& key) {
  PrintedLaw p;
  p.S_T = ref.Has(key + ".S_T") ? ref.Matrix(key + ".S_T") : RowMatrix(ref.At(key + ".S"));
  const YAML::Node K = ref.At(key + ".K");
  p.K = K[0].IsSequence() ? ref.Matrix(key + ".K") : RowMatrix(K);
  if (ref.Has(key + ".Ks") && ref.At(key + ".Ks").IsSequence()) p.Ks = ref.Matrix(key + ".Ks");
  return p;
}

// tableNN.STAGE.CASE: S_lower rows (states below the first m) x surfaces, K_T states x
// controls; S^T is [I_m, S_lower^T].
PrintedLaw LoadTableLaw(const compare::Reference& ref, const std::string& key, int m) {
  const auto dot = key.rfind('.');
  const std::string stage = key.substr(0, dot), kase = key.substr(dot + 1);
  const auto lower = ref.Matrix(stage + ".S_lower." + kase);
  PrintedLaw p;
  p.S_T.resize(m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      Printed e;
      e.present = true;
      e.value = i == j ? 1.0 : 0.0;
      e.text = i == j ? "1" : "0";
      p.S_T[j].push_back(e);
    }
    for (const auto& row : lower) p.S_T[j].push_back(row[j]);
  }
  p.K = TransposePrinted(ref.Matrix(stage + ".K_T." + kase));
  return p;
}

// Printed entry p of matrix `name` against the reproduced value v (compare::
// CompareCoefficient: the normalised 1 of S is structural).
void CompareEntry(LawComparison& lc, const std::string& name, const std::string& entry,
                  const Printed& p, double v) {
  const compare::CoefficientComparison cc =
      compare::CompareCoefficient(p, v, lc.tolerance_percent, name == "S" && p.text == "1");
  if (cc.counted() && !cc.rounds_to_print) lc.worst_percent = std::max(lc.worst_percent, cc.cell.deviation_percent);
  lc.compared += cc.counted();
  lc.exceeding += cc.counted() && !cc.cell.within;
  if (cc.verdict == compare::CoefficientVerdict::kStructural) return;
  lc.entries.push_back({name, entry, p, v, cc});
}

void CompareMatrix(LawComparison& lc, const std::string& name, const PrintedMatrix& pub,
                   const Eigen::MatrixXd& rep, const std::vector<std::string>& cols) {
  for (size_t r = 0; r < pub.size(); ++r)
    for (size_t c = 0; c < pub[r].size(); ++c) {
      if (!pub[r][c].present) continue;
      CompareEntry(lc, name, name + "[" + std::to_string(r) + "][" + cols[c] + "]", pub[r][c],
                   rep(static_cast<int>(r), static_cast<int>(c)));
    }
}

}  // namespace

PrintedLaw LoadPrintedLaw(const compare::Reference& ref, const std::string& key, int m) {
  return key.rfind("control_laws.", 0) == 0 ? LoadControlLaw(ref, key) : LoadTableLaw(ref, key, m);
}

LawComparison CompareLaw(const SurfaceDesign& sd, const PrintedLaw& printed, bool integral,
                         double tolerance_percent) {
  LawComparison lc;
  lc.printed = printed;
  lc.tolerance_percent = tolerance_percent;
  const std::vector<std::string> state_names =
      integral ? std::vector<std::string>{"w", "q", "theta", "z", "zI"}
               : std::vector<std::string>{"w", "q", "theta", "z"};
  CompareMatrix(lc, "S", printed.S_T, sd.S.transpose(), state_names);
  CompareMatrix(lc, "K", printed.K, sd.K, state_names);
  if (!printed.Ks.empty()) CompareMatrix(lc, "Ks", printed.Ks, sd.Ks, {"sigma1", "sigma2"});
  lc.within_tolerance = lc.worst_percent <= tolerance_percent;
  return lc;
}

}  // namespace smc::design
