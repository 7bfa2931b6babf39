// The printed control laws (Eq. 186-187, 201-202, 216-217, Table 17 initial)
// re-derived from A, B and Q by Utkin's method, beside the printed coefficients.
#include <cmath>
#include <cstdio>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/job.h"
#include "pipeline/report/matrix_json.h"

namespace smc::runner {
using report::Eigen;
using report::FormatComplex;
using report::Rows;
namespace {

using compare::FormatNumber;
using compare::FormatPercent;
using compare::Printed;

// Printed S^T (m x n) and K (m x n) of a design, from either layout of the reference.
struct PrintedLaw {
  std::vector<std::vector<Printed>> S_T, K;  // missing entries: !present
  std::vector<std::vector<Printed>> Ks;
};

std::vector<std::vector<Printed>> Transpose(const std::vector<std::vector<Printed>>& a) {
  std::vector<std::vector<Printed>> t(a.empty() ? 0 : a[0].size(),
                                      std::vector<Printed>(a.size()));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < a[i].size(); ++j) t[j][i] = a[i][j];
  return t;
}

using PrintedMatrix = std::vector<std::vector<Printed>>;

// One printed row as a 1 x n matrix.
PrintedMatrix RowMatrix(const YAML::Node& row) {
  std::vector<Printed> r;
  for (const auto& c : row) r.push_back(compare::Reference::Parse(c));
  return {r};
}

// control_laws.NAME: S^T (or its one row S), K (a matrix or one row), and Ks when printed.
PrintedLaw LoadPrintedLaw(const compare::Reference& ref, const std::string& key) {
  PrintedLaw p;
  p.S_T = ref.Has(key + ".S_T") ? ref.Matrix(key + ".S_T") : RowMatrix(ref.At(key + ".S"));
  const YAML::Node K = ref.At(key + ".K");
  p.K = K[0].IsSequence() ? ref.Matrix(key + ".K") : RowMatrix(K);
  if (ref.Has(key + ".Ks") && ref.At(key + ".Ks").IsSequence()) p.Ks = ref.Matrix(key + ".Ks");
  return p;
}

// tableNN.STAGE.CASE: S_lower rows (states below the first m) x surfaces, K_T states x
// controls; S^T is [I_m, S_lower^T].
PrintedLaw LoadPrintedTableLaw(const compare::Reference& ref, const std::string& key, int m) {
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
  p.K = Transpose(ref.Matrix(stage + ".K_T." + kase));
  return p;
}

PrintedLaw LoadPrinted(const compare::Reference& ref, const std::string& key, int m) {
  return key.rfind("control_laws.", 0) == 0 ? LoadPrintedLaw(ref, key) : LoadPrintedTableLaw(ref, key, m);
}

std::string Scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

// "diag(...)" text of the design's Q diagonal.
std::string QText(const std::vector<double>& Q_diag) {
  std::string text;
  for (double q : Q_diag)
    text += (text.empty() ? "" : ", ") + FormatNumber(q, q < 0.1 ? 3 : (q < 1 ? 2 : 0));
  return "diag(" + text + ")";
}

// One design's coefficients against the printed law: the cell table, the printed values
// (result.json) and the counts.
struct LawComparison {
  report::Table cells{{"matrix", "entry", "Published", "Reproduced", "deviation %", "flag"}};
  nlohmann::json printed;        // matrix name -> rows of printed values (null: unreadable)
  double worst_percent = 0.0;    // of the cells not settled by rounding
  int compared = 0, exceeding = 0;
};

// Compares printed entry [r][c] of matrix `name` with the reproduced value v (compare::
// CompareCoefficient: the normalised 1 of S is structural).
void CompareEntry(LawComparison& lc, const std::string& name, const std::string& entry,
                  const Printed& p, double v, double tolerance_percent) {
  const compare::CoefficientComparison cc = compare::CompareCoefficient(p, v, tolerance_percent, name == "S" && p.text == "1");
  if (cc.counted() && !cc.rounds_to_print) lc.worst_percent = std::max(lc.worst_percent, cc.cell.deviation_percent);
  lc.compared += cc.counted();
  lc.exceeding += cc.counted() && !cc.cell.within;
  if (cc.verdict == compare::CoefficientVerdict::kStructural) return;
  lc.cells.Row({name, entry, p.text, FormatNumber(v, 4), cc.structural ? "" : FormatPercent(cc.cell.deviation_percent),
                compare::CoefficientFlag(cc.verdict)});
}

// Every printed entry of one matrix (S^T, K or Ks) against the reproduced one.
void CompareMatrix(LawComparison& lc, const std::string& name,
                   const std::vector<std::vector<Printed>>& pub, const Eigen::MatrixXd& rep,
                   const std::vector<std::string>& cols, double tolerance_percent) {
  nlohmann::json pm = nlohmann::json::array();
  for (size_t r = 0; r < pub.size(); ++r) {
    nlohmann::json prow = nlohmann::json::array();
    for (size_t c = 0; c < pub[r].size(); ++c) {
      const Printed& p = pub[r][c];
      prow.push_back(p.present ? nlohmann::json(p.value) : nlohmann::json(nullptr));
      if (!p.present) continue;
      CompareEntry(lc, name, name + "[" + std::to_string(r) + "][" + cols[c] + "]", p,
                   rep(static_cast<int>(r), static_cast<int>(c)), tolerance_percent);
    }
    pm.push_back(prow);
  }
  lc.printed[name] = pm;
}

// The law re-derived by Utkin's method (Eq. 129, 149) against the printed S, K and Ks.
LawComparison CompareLaw(const design::SurfaceDesign& sd, const PrintedLaw& printed,
                         const scenario::DesignCase& d) {
  LawComparison lc;
  const std::vector<std::string> state_names =
      d.law.integral ? std::vector<std::string>{"w", "q", "theta", "z", "zI"}
                     : std::vector<std::string>{"w", "q", "theta", "z"};
  CompareMatrix(lc, "S", printed.S_T, sd.S.transpose(), state_names, d.tolerance_percent);
  CompareMatrix(lc, "K", printed.K, sd.K, state_names, d.tolerance_percent);
  if (!printed.Ks.empty())
    CompareMatrix(lc, "Ks", printed.Ks, sd.Ks, {"sigma1", "sigma2"}, d.tolerance_percent);
  return lc;
}

nlohmann::json DesignJson(const scenario::DesignCase& d, const design::SurfaceDesign& sd,
                          const LawComparison& lc) {
  nlohmann::json j = {{"name", d.name}, {"equations", d.equations}, {"printed_key", d.printed}};
  j["S"] = Rows(sd.S.transpose());
  j["K"] = Rows(sd.K);
  j["Ks"] = Rows(sd.Ks);
  j["eigenvalues"] = Eigen(sd.eigenvalues);
  j["used_qr_transform"] = sd.used_qr_transform;
  j["invariance_residual"] = sd.invariance_residual;
  j["riccati_relative_residual"] = sd.riccati_relative_residual;
  j["status"] = sd.message;
  j["printed"] = lc.printed;
  j["max_deviation_percent"] = lc.worst_percent;
  return j;
}

// Method, sliding-surface eigenvalues and Ks of one design, before its cell table.
std::string DesignProse(const design::SurfaceDesign& sd) {
  std::string md = "Method: Utkin LQR" +
                   std::string(sd.used_qr_transform ? " with the QR transform (B is not [B1; 0])" : "") +
                   "; " + sd.message + "; invariance residual max|S^T (A + B K)| = " +
                   Scientific(sd.invariance_residual) + ".\n\n";
  md += "Sliding-surface eigenvalues:";
  for (const auto& e : sd.eigenvalues) md += " " + FormatComplex(e);
  md += "\n\nKs = -(S^T B)^-1:";
  for (int r = 0; r < sd.Ks.rows(); ++r) {
    md += " [";
    for (int c = 0; c < sd.Ks.cols(); ++c) md += (c ? ", " : "") + FormatNumber(sd.Ks(r, c), 4);
    md += "]";
  }
  return md;
}

// One design's section of the report: its JSON, its markdown and its summary row.
void AddDesign(JobOutput& out, const scenario::Scenario& s, const scenario::DesignCase& d,
               nlohmann::json& designs, std::string& md, report::Table& summary) {
  const design::BuiltLaw built = design::BuildLaw(s.model, d.law);
  md += "## " + d.name + " (" + d.equations + ")\n\n";
  if (!built.ok) {
    out.solver_failures = true;
    designs.push_back({{"name", d.name}, {"equations", d.equations}, {"printed_key", d.printed},
                       {"status", built.message}});
    md += "Design failed: " + built.message + "\n\n";
    summary.Row({d.name, d.equations, QText(d.law.spec.Q_diag), "", "", "DESIGN FAILED: " + built.message});
    return;
  }
  const int m = static_cast<int>(d.law.planes.size());
  const LawComparison lc = CompareLaw(built.design, LoadPrinted(s.reference(), d.printed, m), d);
  out.cells_compared += lc.compared;
  out.cells_exceeding += lc.exceeding;
  designs.push_back(DesignJson(d, built.design, lc));
  summary.Row({d.name, d.equations, QText(d.law.spec.Q_diag), FormatPercent(lc.worst_percent),
               FormatNumber(d.tolerance_percent, 1), lc.worst_percent <= d.tolerance_percent ? "ok" : "EXCEEDS"});
  md += DesignProse(built.design) + "\n\n" + lc.cells.Markdown() + "\n";
}

}  // namespace

JobOutput RunControlLaws(const scenario::Scenario& s, const scenario::ControlLawsSpec& spec) {
  JobOutput out;
  nlohmann::json designs = nlohmann::json::array();
  std::string md;
  report::Table summary({"design", "equations", "Q", "max deviation % (of cells not settled by rounding)",
                         "tolerance %", "flag"});
  for (const scenario::DesignCase& d : spec.designs) AddDesign(out, s, d, designs, md, summary);
  out.result["designs"] = designs;
  out.title = s.name + ": the printed control laws re-derived from A, B and Q";
  out.markdown = "## Summary\n\n" + summary.Markdown() +
                 "\nEvery printed coefficient is compared (identity and structural zero "
                 "entries of the printed form are checked to be exact). A cell agrees when it is "
                 "within the tolerance or when the reproduced value rounds to the printed digits "
                 "(some zI coefficients are printed with one significant figure). Utkin's reduced "
                 "Riccati equation is solved with SLICOT SB02MD.\n\n" + md;
  out.files.Add("table.csv", summary.Csv());
  out.summary = std::to_string(spec.designs.size()) + " laws, " + std::to_string(out.cells_compared) +
                " printed coefficients, " + std::to_string(out.cells_exceeding) +
                " outside tolerance";
  return out;
}

}  // namespace smc::runner
