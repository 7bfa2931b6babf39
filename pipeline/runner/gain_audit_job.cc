// Audit of Tables 15-17: K^T and the sliding-surface eigenvalues recomputed from
// every printed surface (K = -(S^T B)^-1 S^T A, eig(A22 - A21 S2^T)), cell by cell.
// A cell agrees within the relative tolerance, or within what the rounding of the
// printed S (half a unit of each printed digit, propagated to first order) and of
// the printed cell allows; a cell that agrees neither way is flagged as a misprint.
#include <cmath>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/matrix_json.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
using compare::FormatPercent;
using compare::Printed;

struct AuditCase {
  Eigen::MatrixXd K_T;                      // n x 2, from the decoded B
  Eigen::MatrixXd K_T_printed_Ks;           // n x 2, Ks of Eq. 217 times S^T A
  std::vector<std::complex<double>> eig;
  Eigen::MatrixXd K_T_bound;                // first-order rounding bound per cell
  std::vector<double> eig_bound;
  bool ok = false;
  std::string message;
};

AuditCase Evaluate(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                   const Eigen::MatrixXd& Ks_printed,
                   const std::vector<std::vector<Printed>>& lower) {
  const int m = 2, n = static_cast<int>(A.rows());
  auto surface = [&](const Eigen::MatrixXd& low) {
    Eigen::MatrixXd S(n, m);
    S.topRows(m) = Eigen::MatrixXd::Identity(m, m);
    S.bottomRows(n - m) = low;
    return S;
  };
  Eigen::MatrixXd low(n - m, m), half(n - m, m);
  for (int i = 0; i < n - m; ++i)
    for (int j = 0; j < m; ++j) {
      low(i, j) = lower[i][j].value;
      half(i, j) = lower[i][j].HalfUnit();
    }
  AuditCase out;
  const design::SurfaceDesign d = design::GainsFromSurface(A, B, surface(low));
  if (!d.ok) {
    out.message = d.message;
    return out;
  }
  out.K_T = d.K.transpose();
  // With S = [I; S2] and B = [B1; 0], S^T B = B1 for every surface: the printed
  // Ks = -B1^-1 of Eq. 217 (five digits) is a second, independent route to K.
  out.K_T_printed_Ks = (Ks_printed * surface(low).transpose() * A).transpose();
  out.eig = d.eigenvalues;
  out.K_T_bound = Eigen::MatrixXd::Zero(n, m);
  out.eig_bound.assign(out.eig.size(), 0.0);
  constexpr double kStep = 1e-7;
  for (int i = 0; i < n - m; ++i)
    for (int j = 0; j < m; ++j) {
      Eigen::MatrixXd up = low, dn = low;
      up(i, j) += kStep;
      dn(i, j) -= kStep;
      const auto du = design::GainsFromSurface(A, B, surface(up));
      const auto dd = design::GainsFromSurface(A, B, surface(dn));
      out.K_T_bound += ((du.K - dd.K).transpose() / (2 * kStep)).cwiseAbs() * half(i, j);
      for (size_t k = 0; k < out.eig.size() && k < du.eigenvalues.size(); ++k)
        out.eig_bound[k] += std::abs(du.eigenvalues[k] - dd.eigenvalues[k]) / (2 * kStep) * half(i, j);
    }
  out.ok = true;
  return out;
}

const std::vector<std::string>& StateNames(bool integral) {
  static const std::vector<std::string> four = {"w", "q", "theta", "z"};
  static const std::vector<std::string> five = {"w", "q", "theta", "z", "zI"};
  return integral ? five : four;
}

}  // namespace

std::string FormatComplex(const std::complex<double>& z, int decimals) {
  std::string s = FormatNumber(z.real(), decimals);
  if (std::abs(z.imag()) < 0.5 * std::pow(10.0, -decimals)) return s;
  return s + (z.imag() < 0 ? "-" : "+") + FormatNumber(std::abs(z.imag()), decimals) + "i";
}

JobOutput RunGainAudit(const scenario::Scenario& s, const scenario::AuditSpec& spec) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  const std::vector<int> planes = {kBow, kStern};
  Eigen::MatrixXd Ks_printed(2, 2);
  {
    const auto ks = ref.Matrix("control_laws.mimo_basic.Ks");
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) Ks_printed(r, c) = ks[r][c].value;
  }
  int explained_by_B = 0;
  std::vector<std::string> cases;
  for (const auto& c : ref.At("cases")) cases.push_back(c.Scalar());

  nlohmann::json audit = nlohmann::json::array();
  report::Table summary({"table", "stage", "case", "max K deviation %", "max eigenvalue error",
                         "flag"});
  std::string details, b_details;
  int flagged = 0;
  for (const std::string& table : spec.tables) {
    const bool integral = table == "table17";
    const Eigen::MatrixXd A = design::DesignA(s.model, integral);
    const Eigen::MatrixXd B = design::DesignB(s.model, planes, integral);
    for (const std::string stage : {"initial", "optimized"}) {
      for (const std::string& kase : cases) {
        const std::string base = table + "." + stage;
        const auto lower = ref.Matrix(base + ".S_lower." + kase);
        const auto K_pub = ref.Matrix(base + ".K_T." + kase);
        const auto eig_pub = ref.Eigenvalues(base + ".eigenvalues." + kase);
        const AuditCase a = Evaluate(A, B, Ks_printed, lower);
        nlohmann::json j = {{"table", table}, {"stage", stage}, {"case", kase}};
        if (!a.ok) {
          j["flag"] = "not evaluated: " + a.message;
          out.solver_failures = true;
          audit.push_back(j);
          continue;
        }
        std::vector<std::string> problems, notes;
        double worst = 0.0;
        nlohmann::json kpub = nlohmann::json::array();
        for (size_t r = 0; r < K_pub.size(); ++r) {
          nlohmann::json row = nlohmann::json::array();
          for (size_t c = 0; c < K_pub[r].size(); ++c) {
            const Printed& p = K_pub[r][c];
            row.push_back(p.value);
            const double v = a.K_T(static_cast<int>(r), static_cast<int>(c));
            const double diff = std::abs(v - p.value);
            const double pct = p.value != 0.0 ? 100.0 * diff / std::abs(p.value) : 0.0;
            if (p.value != 0.0) worst = std::max(worst, pct);
            const bool by_pct = p.value != 0.0 && pct <= spec.K_tolerance_percent;
            const double allowed =
                a.K_T_bound(static_cast<int>(r), static_cast<int>(c)) + p.HalfUnit() + 1e-12;
            const bool by_rounding = diff <= allowed;
            const double alt = a.K_T_printed_Ks(static_cast<int>(r), static_cast<int>(c));
            const double alt_diff = std::abs(alt - p.value);
            const bool by_printed_Ks =
                (p.value != 0.0 && 100.0 * alt_diff / std::abs(p.value) <= spec.K_tolerance_percent) ||
                alt_diff <= allowed;
            ++out.cells_compared;
            if (!by_pct && !by_rounding && by_printed_Ks) {
              ++explained_by_B;
              notes.push_back("K_T[" + StateNames(integral)[r] + "][" + (c ? "stern" : "bow") +
                              "] printed " + p.text + ": " + FormatNumber(v, 4) + " (" +
                              FormatPercent(pct) + " %) from the decoded B, " +
                              FormatNumber(alt, 4) + " with the printed Ks of Eq. 217");
            }
            if (!by_pct && !by_rounding && !by_printed_Ks) {
              ++out.cells_exceeding;
              problems.push_back("K_T[" + StateNames(integral)[r] + "][" + (c ? "stern" : "bow") +
                                 "] printed " + p.text + ", the printed S gives " +
                                 FormatNumber(v, 4) + " (" + FormatPercent(pct) +
                                 " %; rounding allows +-" +
                                 FormatNumber(a.K_T_bound(static_cast<int>(r), static_cast<int>(c)) + p.HalfUnit(), 4) + ")");
            }
          }
          kpub.push_back(row);
        }
        double worst_eig = 0.0;
        for (size_t k = 0; k < eig_pub.size() && k < a.eig.size(); ++k) {
          const double err = std::abs(a.eig[k] - eig_pub[k]);
          worst_eig = std::max(worst_eig, err);
          ++out.cells_compared;
          if (err > spec.eigenvalue_tolerance && err > a.eig_bound[k] + 1e-4) {
            ++out.cells_exceeding;
            problems.push_back("eigenvalue " + FormatComplex(eig_pub[k]) + " printed, the printed S gives " +
                               FormatComplex(a.eig[k]) + " (error " + FormatNumber(err, 4) + ")");
          }
        }
        for (const auto& e : eig_pub)
          if (e.real() > 0)
            problems.push_back("the printed optimum has an unstable sliding-surface eigenvalue " +
                               FormatComplex(e) + ": it breaks its own constraint real(eig) < E");
        std::string flag = !problems.empty() ? "MISPRINT" : (notes.empty() ? "ok" : "ok with the printed Ks");
        if (!notes.empty()) {
          b_details += "- **" + table + " " + stage + " " + kase + "**: ";
          for (size_t i = 0; i < notes.size(); ++i) b_details += (i ? "; " : "") + notes[i];
          b_details += "\n";
        }
        if (!problems.empty()) {
          ++flagged;
          details += "- **" + table + " " + stage + " " + kase + "**: ";
          for (size_t i = 0; i < problems.size(); ++i) details += (i ? "; " : "") + problems[i];
          details += "\n";
        }
        j["K_T"] = Rows(a.K_T);
        j["K_T_published"] = kpub;
        j["K_T_rounding_bound"] = Rows(a.K_T_bound);
        j["max_deviation_percent"] = worst;
        j["eigenvalues"] = Eigen(a.eig);
        nlohmann::json ep = nlohmann::json::array();
        for (const auto& e : eig_pub) ep.push_back({e.real(), e.imag()});
        j["eigenvalues_published"] = ep;
        j["max_eigenvalue_error"] = worst_eig;
        j["flag"] = flag;
        j["problems"] = problems;
        j["explained_by_rounding_of_B"] = notes;
        j["K_T_with_printed_Ks"] = Rows(a.K_T_printed_Ks);
        audit.push_back(j);
        summary.Row({table, stage, kase, FormatPercent(worst), FormatNumber(worst_eig, 4), flag});
      }
    }
  }
  out.result["audit"] = audit;
  out.title = s.name + ": K^T and sliding-surface eigenvalues of Tables 15-17 recomputed from the printed surfaces";
  out.markdown =
      "Each printed surface S (rows w, q are the identity) gives K = -(S^T B)^-1 S^T A and the "
      "eigenvalues of A22 - A21 S2^T with the decoded A and B (Table 17 with zI appended). A cell "
      "agrees within " + FormatNumber(spec.K_tolerance_percent, 1) + " % (eigenvalues +-" +
      FormatNumber(spec.eigenvalue_tolerance, 3) +
      "), or within the first-order effect of half a unit in every printed digit of S plus half a "
      "unit of the printed cell. Anything else is flagged.\n\n" + summary.Markdown() +
      "\n## Flagged cases (misprints)\n\n" + (details.empty() ? std::string("None.\n") : details) +
      "\n## Cells that agree only through the printed Ks\n\n"
      "Where a surface makes K the small difference of large terms, the rounding of the printed B "
      "(0.00077 has two significant figures) shows. K is then recomputed a second way, as "
      "Ks S^T A with the five-digit Ks of Eq. 217 (S^T B = B1 for every printed surface); a cell "
      "that agrees that way is not a misprint.\n\n" +
      (b_details.empty() ? std::string("None.\n") : b_details);
  out.files.Add("table.csv", summary.Csv());
  out.summary = std::to_string(out.cells_compared) + " printed cells audited, " +
                std::to_string(flagged) + " cases flagged as misprints (" +
                std::to_string(out.cells_exceeding) + " cells), " + std::to_string(explained_by_B) +
                " cells agree only through the printed Ks";
  return out;
}

}  // namespace smc::runner
