#include "pipeline/ensemble/periscope_members.h"

#include <vector>

#include "pipeline/ensemble/member_stream.h"
#include "pipeline/periscope/periscope_case.h"

namespace smc::ensemble {

std::uint64_t MemberSeaSeed(std::uint64_t seed, std::uint64_t member) {
  MemberStream stream(seed, member, Stream::kSea);
  const std::uint64_t s = stream.Bits();
  return s == 0 ? 1 : s;
}

namespace {

std::shared_ptr<const waves::WaveField> Field(const SuboffModel& nominal, const periscope::Case& spec,
                                              bool vectorised_loads) {
  waves::WaveFieldOptions o = periscope::WaveFieldOptionsOf(spec);
  o.vectorised_loads = vectorised_loads;
  return std::make_shared<const waves::WaveField>(nominal, periscope::SeaStateOf(spec.sea_state, spec.structure.sea_state_periods), o);
}

}  // namespace

std::shared_ptr<const waves::WaveField> PhaseBaseField(const SuboffModel& nominal,
                                                       const PeriscopeSetup& setup) {
  if (!(setup.sea_per_member && setup.phases_only)) return nullptr;
  return Field(nominal, setup.sea, setup.vectorised_loads);
}

periscope::SeaCase MemberSea(const SuboffModel& nominal, const PeriscopeSetup& setup,
                             std::uint64_t seed, std::uint64_t member,
                             const std::shared_ptr<const waves::WaveField>& phase_base) {
  periscope::Case spec = setup.sea;
  if (setup.sea_per_member) spec.realisation.seed = MemberSeaSeed(seed, member);
  if (setup.sea_per_member && setup.phases_only) {
    const std::shared_ptr<const waves::WaveField> base =
        phase_base ? phase_base : PhaseBaseField(nominal, setup);
    std::vector<double> phases;
    for (const waves::WaveComponent& c : waves::RealiseSea(periscope::SeaStateOf(spec.sea_state, spec.structure.sea_state_periods),
                                                           spec.realisation, nominal.hull.gravity_ft_s2))
      phases.push_back(c.phase_rad);
    return {spec, base->WithPhases(phases)};
  }
  if (setup.vectorised_loads) return {spec, Field(nominal, spec, true)};
  return periscope::MakeSeaCase(nominal, spec);
}

periscope::BuiltScheme BuildPeriscopeLoop(const SuboffModel& nominal, const periscope::SeaCase& sea,
                                          const periscope::Design& design,
                                          const PeriscopeSetup& setup) {
  if (setup.approach) return periscope::BuildApproach(nominal, sea, design, setup.approach_spec);
  return periscope::BuildScheme(nominal, sea, design, setup.protocol);
}

sim::IntegratorOptions PeriscopeIntegrator(const PeriscopeSetup& setup) {
  if (setup.approach) return periscope::ApproachIntegrator(setup.approach_spec);
  return periscope::ProtocolIntegrator(setup.protocol);
}

}  // namespace smc::ensemble
