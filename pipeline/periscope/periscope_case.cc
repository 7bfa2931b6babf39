#include "pipeline/periscope/periscope_case.h"

#include <cstdio>
#include <stdexcept>

#include "pipeline/common/progress.h"

namespace smc::periscope {

std::string Case::Validate() const { return schema::Validate(*this); }

const schema::Names<std::string>& Case::CaseNames() {
  static const schema::Names<std::string> names = {
      {"ss3_head", "ss3_head"}, {"ss3_beam", "ss3_beam"}, {"ss4_head", "ss4_head"}, {"ss4_beam", "ss4_beam"}};
  return names;
}

Case CaseByName(const std::string& name) {
  Case c;
  c.name = name;
  if (name == "ss3_head" || name == "ss3_beam") c.sea_state = 3;
  else if (name == "ss4_head" || name == "ss4_beam") c.sea_state = 4;
  else
    throw std::invalid_argument("case '" + name +
                                "' is not one of ss3_head, ss3_beam, ss4_head, ss4_beam");
  c.heading_deg = name.ends_with("head") ? waves::kHeadSeasDeg : waves::kBeamSeasDeg;
  return c;
}

std::vector<Case> ChapterCases(const waves::RealisationOptions& realisation,
                               std::uint64_t seed_base) {
  std::vector<Case> out;
  std::uint64_t i = 0;
  for (const char* n : {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"}) {
    Case c = CaseByName(n);
    c.realisation = realisation;
    c.realisation.seed = seed_base + i++;
    out.push_back(c);
  }
  return out;
}

waves::WaveFieldOptions WaveFieldOptionsOf(const Case& c) {
  waves::WaveFieldOptions o;
  o.heading_deg = c.heading_deg;
  o.realisation = c.realisation;
  o.slowly_varying_suction = c.slowly_varying_suction;
  // H7: the incident-pressure part alone, half of Taylor's (rho A + m33) with m33 = rho A.
  if (c.structure.first_order_force == FirstOrderForce::kFroudeKrylov) o.first_order_scale = 0.5;
  return o;
}

std::shared_ptr<const waves::WaveField> BuildWaveField(const SuboffModel& model, const Case& c) {
  const waves::WaveFieldOptions o = WaveFieldOptionsOf(c);
  // A build of many components is long: its progress goes to stderr (progress.h: silent for
  // the first second, then a live line on a terminal, one line per quarter elsewhere).
  TaskProgress progress(ProgressBoard::For(stderr),
                        "wave field " + c.name + " (seed " + std::to_string(c.realisation.seed) + ")",
                        static_cast<std::size_t>(c.realisation.components), "components");
  auto field = std::make_shared<const waves::WaveField>(
      model, SeaStateOf(c.sea_state, c.structure.sea_state_periods), o,
      [&](std::size_t done, std::size_t) { progress.Step(done); });
  progress.Finish("built");
  return field;
}

}  // namespace smc::periscope
