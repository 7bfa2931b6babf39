#pragma once
// Scenario files (scenarios/*.yaml, format in scenarios/README.md): what to compute,
// loaded strictly into an immutable, fully resolved Scenario. Paths inside a
// scenario are relative to the scenario file. Every defaulted key is written back
// into `resolved`, which the reports store beside their numbers.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/design/law_builder.h"

namespace smc::scenario {

struct ControllerSpec {
  design::LawRequest law;       // planes, integral, law spec, phi, eta, delta_max, family
  std::string variant;          // basic | feedforward_nonlinear | feedforward_linear | integral | linear
  std::string family_name;      // sliding_mode | state_feedback
};

struct Disturbance {
  double F_d_ft_s2 = 0.0;
  double M_d_rad_s2 = 0.0;
};

struct Comparison {
  std::string table;                          // key in the reference file, e.g. table13
  std::map<std::string, double> tolerance;    // per column: percent (or absolute, see README)
};

struct SteadyStateSpec {
  ControllerSpec controller;
  Disturbance disturbance;
  std::vector<double> eta_over_eta_crit;
  int as_printed_sign_sigma = -1;
};

struct DesignCase {
  std::string name;
  std::string equations;         // e.g. "Eq. 186-187"
  design::LawRequest law;
  std::string printed;           // reference key: control_laws.NAME or tableNN.STAGE.CASE
  double tolerance_percent = 2.0;
};

struct AuditSpec {
  std::vector<std::string> tables;    // table15, table16, table17
  double K_tolerance_percent = 0.5;
  double eigenvalue_tolerance = 0.001;
};

struct Scenario {
  std::string name;
  std::string kind;               // steady_state | control_laws | gain_audit | ...
  std::string description;
  std::string file;
  std::string model_file;
  std::string reference_file;
  SuboffModel model;
  nlohmann::json resolved;        // the scenario as run, defaults filled in
  std::optional<Comparison> compare;
  std::optional<SteadyStateSpec> steady_state;
  std::vector<DesignCase> designs;
  std::optional<AuditSpec> audit;
  YAML::Node extra;               // kind-specific sections parsed by their own stage
};

// Throws InputError (file, key, line, expectation) on any defect.
Scenario LoadScenario(const std::string& path);

// Parses a `controller:` mapping (shared by every kind that has one).
ControllerSpec ParseController(YamlMap& map, const SuboffModel& model);

// YAML -> JSON (numbers stay numbers, .inf stays a string).
nlohmann::json YamlToJson(const YAML::Node& node);

}  // namespace smc::scenario
