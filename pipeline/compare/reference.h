#pragma once
// Read-only access to the published numbers (reference/thesis_tables.yaml). The
// reference is used only for the diff columns of the reports and as the printed
// inputs of the gain audit and the printed-law evaluations, never as a result.
#include <complex>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace smc::compare {

// One printed number with its printed precision (from the YAML text, e.g. "0.0170").
struct Printed {
  bool present = false;   // false for null / missing cells (unreadable in the OCR)
  bool infinite = false;  // ".inf" cells ("Infinity" in the thesis)
  double value = 0.0;
  int decimals = 0;       // digits after the decimal point as printed
  std::string text;
  double HalfUnit() const;  // 0.5 * 10^-decimals
};

class Reference {
 public:
  explicit Reference(const std::string& path);  // InputError if unreadable

  // Dotted path, e.g. "table13.eta_crit" or "table15.initial.S_lower.ss3_head".
  YAML::Node At(const std::string& dotted) const;
  bool Has(const std::string& dotted) const;
  Printed Number(const std::string& dotted) const;
  // The printed number's value; NaN when the cell is absent or unreadable.
  double Value(const std::string& dotted) const;
  static Printed Parse(const YAML::Node& node);
  std::vector<std::vector<Printed>> Matrix(const std::string& dotted) const;
  // "a+bi" strings as printed in Tables 15-17.
  std::vector<std::complex<double>> Eigenvalues(const std::string& dotted) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  YAML::Node root_;
};

// The printed ratio optimised / initial RMS error of `table` (e.g. "table15") in case `case_name`
// (`<table>.optimized.rms_error_ft.<case>` / `<table>.initial.rms_error_ft.<case>`); NaN when
// either is absent or unreadable.
double PrintedRmsRatio(const Reference& ref, const std::string& table, const std::string& case_name);

}  // namespace smc::compare
