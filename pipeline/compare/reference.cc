#include "pipeline/compare/reference.h"

#include <cmath>
#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/common/strict_yaml.h"

namespace smc::compare {

double Printed::HalfUnit() const { return 0.5 * std::pow(10.0, -decimals); }

Reference::Reference(const std::string& path) : file_(path), root_(LoadYamlFile(path)) {}

YAML::Node Reference::At(const std::string& dotted) const {
  // Node::reset rebinds without assigning through (operator= would overwrite the tree).
  YAML::Node node;
  node.reset(root_);
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) {
    const YAML::Node& current = node;
    const YAML::Node child = current[part];
    if (!current.IsMap() || !child)
      throw InputError(file_, dotted, 0, "this entry of the published tables (missing '" + part + "')");
    node.reset(child);
  }
  return node;
}

bool Reference::Has(const std::string& dotted) const {
  try {
    At(dotted);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

Printed Reference::Parse(const YAML::Node& node) {
  Printed p;
  if (!node || node.IsNull() || !node.IsScalar()) return p;
  p.text = node.Scalar();
  if (p.text == ".inf" || p.text == "-.inf") {
    p.present = true;
    p.infinite = true;
    p.value = p.text[0] == '-' ? -INFINITY : INFINITY;
    return p;
  }
  p.value = std::stod(p.text);
  const auto dot = p.text.find('.');
  p.decimals = dot == std::string::npos ? 0 : static_cast<int>(p.text.size() - dot - 1);
  p.present = true;
  return p;
}

Printed Reference::Number(const std::string& dotted) const { return Parse(At(dotted)); }

double Reference::Value(const std::string& dotted) const {
  if (!Has(dotted)) return NAN;
  const Printed p = Number(dotted);
  return p.present ? p.value : NAN;
}

double PrintedRmsRatio(const Reference& ref, const std::string& table, const std::string& case_name) {
  return ref.Value(table + ".optimized.rms_error_ft." + case_name) /
         ref.Value(table + ".initial.rms_error_ft." + case_name);
}

std::vector<std::vector<Printed>> Reference::Matrix(const std::string& dotted) const {
  const YAML::Node node = At(dotted);
  std::vector<std::vector<Printed>> out;
  for (const auto& row : node) {
    std::vector<Printed> r;
    for (const auto& cell : row) r.push_back(Parse(cell));
    out.push_back(r);
  }
  return out;
}

std::vector<std::complex<double>> Reference::Eigenvalues(const std::string& dotted) const {
  std::vector<std::complex<double>> out;
  for (const auto& item : At(dotted)) {
    std::string s = item.Scalar();
    double re = 0, im = 0;
    const size_t i = s.find('i');
    if (i == std::string::npos) {
      re = std::stod(s);
    } else {
      // split at the sign that starts the imaginary part (not the leading one)
      size_t k = s.find_last_of("+-", i);
      re = std::stod(s.substr(0, k));
      im = std::stod(s.substr(k, i - k));
    }
    out.emplace_back(re, im);
  }
  return out;
}

}  // namespace smc::compare
