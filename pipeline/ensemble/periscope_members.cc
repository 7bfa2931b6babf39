#include "pipeline/ensemble/periscope_members.h"

#include "pipeline/ensemble/member_stream.h"

namespace smc::ensemble {

std::uint64_t MemberSeaSeed(std::uint64_t seed, std::uint64_t member) {
  MemberStream stream(seed, member, Stream::kSea);
  const std::uint64_t s = stream.Bits();
  return s == 0 ? 1 : s;
}

periscope::SeaCase MemberSea(const SuboffModel& nominal, const PeriscopeSetup& setup,
                             std::uint64_t seed, std::uint64_t member) {
  periscope::Case spec = setup.sea;
  if (setup.sea_per_member) spec.realisation.seed = MemberSeaSeed(seed, member);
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
