// The printed control laws (Eq. 186-187, 201-202, 216-217, Table 17 initial)
// re-derived from A, B and Q by Utkin's method, beside the printed coefficients.
#include <cmath>
#include <cstdio>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/matrix_json.h"

namespace smc::runner {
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

PrintedLaw LoadPrinted(const compare::Reference& ref, const std::string& key, int m) {
  PrintedLaw p;
  if (key.rfind("control_laws.", 0) == 0) {
    if (ref.Has(key + ".S_T")) {
      p.S_T = ref.Matrix(key + ".S_T");
    } else {
      std::vector<Printed> row;
      for (const auto& c : ref.At(key + ".S")) row.push_back(compare::Reference::Parse(c));
      p.S_T = {row};
    }
    const YAML::Node K = ref.At(key + ".K");
    if (K[0].IsSequence()) {
      p.K = ref.Matrix(key + ".K");
    } else {
      std::vector<Printed> row;
      for (const auto& c : K) row.push_back(compare::Reference::Parse(c));
      p.K = {row};
    }
    if (ref.Has(key + ".Ks") && ref.At(key + ".Ks").IsSequence()) p.Ks = ref.Matrix(key + ".Ks");
    return p;
  }
  // tableNN.STAGE.CASE: S_lower rows (states below the first m) x surfaces, K_T states x controls.
  const auto dot = key.rfind('.');
  const std::string stage = key.substr(0, dot), kase = key.substr(dot + 1);
  const auto lower = ref.Matrix(stage + ".S_lower." + kase);
  std::vector<std::vector<Printed>> S_T(m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < m; ++i) {
      Printed e;
      e.present = true;
      e.value = i == j ? 1.0 : 0.0;
      e.text = i == j ? "1" : "0";
      S_T[j].push_back(e);
    }
    for (const auto& row : lower) S_T[j].push_back(row[j]);
  }
  p.S_T = S_T;
  p.K = Transpose(ref.Matrix(stage + ".K_T." + kase));
  return p;
}

std::string Scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

}  // namespace

JobOutput RunControlLaws(const scenario::Scenario& s, const scenario::ControlLawsSpec& spec) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  nlohmann::json designs = nlohmann::json::array();
  std::string md;
  report::Table summary({"design", "equations", "Q", "max deviation % (of cells not settled by rounding)",
                         "tolerance %", "flag"});
  for (const scenario::DesignCase& d : spec.designs) {
    const design::BuiltLaw built = design::BuildLaw(s.model, d.law);
    const int m = static_cast<int>(d.law.planes.size());
    nlohmann::json j = {{"name", d.name}, {"equations", d.equations}, {"printed_key", d.printed}};
    std::string qtext;
    for (double q : d.law.spec.Q_diag) qtext += (qtext.empty() ? "" : ", ") + FormatNumber(q, q < 0.1 ? 3 : (q < 1 ? 2 : 0));
    md += "## " + d.name + " (" + d.equations + ")\n\n";
    if (!built.ok) {
      out.solver_failures = true;
      j["status"] = built.message;
      designs.push_back(j);
      md += "Design failed: " + built.message + "\n\n";
      summary.Row({d.name, d.equations, "diag(" + qtext + ")", "", "", "DESIGN FAILED: " + built.message});
      continue;
    }
    const design::SurfaceDesign& sd = built.design;
    const Eigen::MatrixXd ST = sd.S.transpose();
    j["S"] = Rows(ST);
    j["K"] = Rows(sd.K);
    j["Ks"] = Rows(sd.Ks);
    j["eigenvalues"] = Eigen(sd.eigenvalues);
    j["used_qr_transform"] = sd.used_qr_transform;
    j["invariance_residual"] = sd.invariance_residual;
    j["riccati_relative_residual"] = sd.riccati_relative_residual;
    j["status"] = sd.message;
    const PrintedLaw printed = LoadPrinted(ref, d.printed, m);
    nlohmann::json pj;
    double worst = 0.0;
    report::Table t({"matrix", "entry", "Published", "Reproduced", "deviation %", "flag"});
    auto compare_matrix = [&](const std::string& name, const std::vector<std::vector<Printed>>& pub,
                              const Eigen::MatrixXd& rep, const std::vector<std::string>& cols) {
      nlohmann::json pm = nlohmann::json::array();
      for (size_t r = 0; r < pub.size(); ++r) {
        nlohmann::json prow = nlohmann::json::array();
        for (size_t c = 0; c < pub[r].size(); ++c) {
          const Printed& p = pub[r][c];
          prow.push_back(p.present ? nlohmann::json(p.value) : nlohmann::json(nullptr));
          if (!p.present) continue;
          const double v = rep(static_cast<int>(r), static_cast<int>(c));
          auto cc = compare::CompareCell(p, v, d.tolerance_percent);
          // A coefficient printed with one or two significant figures carries no more than
          // its last digit: reproducing that digit is agreement too.
          const bool rounds_to_print = std::abs(v - p.value) <= p.HalfUnit();
          if (rounds_to_print) cc.within = true;
          // an exact identity/zero entry of the printed form is not a printed coefficient
          const bool structural = p.value == 0.0 || (name == "S" && p.text == "1");
          if (!structural && !rounds_to_print) worst = std::max(worst, cc.deviation_percent);
          out.cells_compared += !structural;
          out.cells_exceeding += !structural && !cc.within;
          if (structural && std::abs(v - p.value) < 1e-9) continue;
          t.Row({name, name + "[" + std::to_string(r) + "][" + cols[c] + "]", p.text,
                 FormatNumber(v, 4), structural ? "" : FormatPercent(cc.deviation_percent),
                 cc.within ? (rounds_to_print && cc.deviation_percent > d.tolerance_percent
                                  ? "ok (rounds to the printed digit)"
                                  : "ok")
                           : (structural ? "structural zero differs" : "EXCEEDS")});
        }
        pm.push_back(prow);
      }
      pj[name] = pm;
    };
    const std::vector<std::string> state_names =
        d.law.integral ? std::vector<std::string>{"w", "q", "theta", "z", "zI"}
                       : std::vector<std::string>{"w", "q", "theta", "z"};
    compare_matrix("S", printed.S_T, ST, state_names);
    compare_matrix("K", printed.K, sd.K, state_names);
    if (!printed.Ks.empty()) compare_matrix("Ks", printed.Ks, sd.Ks, {"sigma1", "sigma2"});
    j["printed"] = pj;
    j["max_deviation_percent"] = worst;
    designs.push_back(j);
    const bool ok = worst <= d.tolerance_percent;
    summary.Row({d.name, d.equations, "diag(" + qtext + ")", FormatPercent(worst),
                 FormatNumber(d.tolerance_percent, 1), ok ? "ok" : "EXCEEDS"});
    md += "Method: Utkin LQR" + std::string(sd.used_qr_transform ? " with the QR transform (B is not [B1; 0])" : "") +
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
    md += "\n\n" + t.Markdown() + "\n";
  }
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
