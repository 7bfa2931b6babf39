#pragma once
// The four sea cases of Tables 15-18 (docs/periscope_depth.md): sea state 3 or 4, head (180 deg)
// or beam (90 deg) seas, at six knots. One case is one fixed realisation of the sea (seed, N
// components, band), so every controller compared within a case meets the same waves, and its
// calibrated wave-force scales (docs/rebuilt.md).
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/sea_structure.h"
#include "pipeline/periscope/trim_wave_disturbance.h"
#include "pipeline/waves/wave_field.h"

namespace smc::periscope {

struct Case {
  std::string name;                 // ss3_head, ss3_beam, ss4_head, ss4_beam
  int sea_state = 3;                // 3 or 4 (Bales 1983, sea_spectrum.h)
  double heading_deg = waves::kHeadSeasDeg;
  waves::RealisationOptions realisation;  // N, seed, band
  WaveScales scales;                // calibrated (calibration.h) or given
  // Second-order force: the mean suction alone (false) or with its slowly varying part
  // (true; waves::WaveFieldOptions::slowly_varying_suction).
  bool slowly_varying_suction = false;
  // The structural options of the sea (issue 20, docs/sea_study.md); the baseline by default.
  SeaStructure structure;

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON. In a
  // scenario the case is named (`case`), and its sea state and heading follow from the name.
  static constexpr const char* kSchemaName = "Case";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Choice("name", &name, CaseNames());
    a->Visit("sea_state", &sea_state, schema::kDerived,
             Check([&] { return sea_state == 3 || sea_state == 4; }, "sea state 3 or 4"));
    a->Visit("heading_deg", &heading_deg, schema::kDerived,
             Check([&] { return std::isfinite(heading_deg); }, "a finite heading in deg"));
    a->Visit("realisation", &realisation, schema::kInline);
    a->Visit("scales", &scales, schema::kDerived);
    a->Choice("second_order", &slowly_varying_suction, {{false, "mean"}, {true, "slowly_varying"}});
    a->Visit("structure", &structure);  // waves.structure (docs/sea_study.md), baseline by default
  }
  // The four case names of the chapter, as a Choice of the schema.
  static const schema::Names<std::string>& CaseNames();
};

// The four cases of the chapter, with the given realisation options and seed_base + index as
// seed (ss3_head 0, ss3_beam 1, ss4_head 2, ss4_beam 3); unit scales.
std::vector<Case> ChapterCases(const waves::RealisationOptions& realisation,
                               std::uint64_t seed_base);

// "ss3_head" -> sea state 3, 180 deg, etc.; throws std::invalid_argument otherwise.
Case CaseByName(const std::string& name);

// The case's wave field with unit scales (the scales are applied by TrimWaveDisturbance).
// Construction costs some 40-100 ms: build it once per case and share it (immutable).
std::shared_ptr<const waves::WaveField> BuildWaveField(const SuboffModel& model, const Case& c);
// The wave-field options BuildWaveField uses for the case (heading, realisation, second order).
waves::WaveFieldOptions WaveFieldOptionsOf(const Case& c);

}  // namespace smc::periscope
