// The option structs of periscope/ follow the one validation convention (docs/conventions.md):
// `std::string Validate() const` is "" when valid, otherwise the sentence that names the field
// and the rule, and the stage that takes the options reports that sentence unchanged.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tests/support/thrown_message.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/periscope_case.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"

namespace smc::periscope {
namespace {

// The message of the std::invalid_argument a call throws ("" when it throws none).
template <typename F>
std::string ThrownMessage(F f) { return test_support::InvalidArgumentText(f); }

TEST(SpreadOptions, ValidateNamesTheFieldAndMembersReportIt) {
  EXPECT_EQ(SpreadOptions{}.Validate(), "");
  SpreadOptions o;
  o.realisations = 1;
  const std::string why =
      "SpreadOptions.realisations = 1: expected an integer in [2, 256] (member 0 is the case's own "
      "realisation).";
  EXPECT_EQ(o.Validate(), why);
  EXPECT_EQ(ThrownMessage([&] { EnsembleMembers(Case{}, o); }), why);
  o = SpreadOptions{};
  o.seed_stride = 0;
  EXPECT_EQ(o.Validate(), "SpreadOptions.seed_stride = 0: expected a positive integer.");
}

TEST(ReplicateOptions, ValidateNamesTheField) {
  EXPECT_EQ(ReplicateOptions{}.Validate(), "");
  ReplicateOptions o;
  o.replicates = 4097;
  EXPECT_EQ(o.Validate(), "ReplicateOptions.replicates = 4097: expected an integer in [0, 4096].");
  o = ReplicateOptions{};
  o.protocols.clear();
  EXPECT_EQ(o.Validate(), "ReplicateOptions.protocols (0 entries): expected a list of fixed and/or redraw.");
  o = ReplicateOptions{};
  o.threads = 0;
  EXPECT_EQ(o.Validate(), "ReplicateOptions.threads = 0: expected an integer in [1, 64].");
}

TEST(CalibrationOptions, ValidateNamesTheFieldAndCalibrateWithReportsIt) {
  EXPECT_EQ(CalibrationOptions{}.Validate(), "");
  CalibrationOptions o;
  o.a_max = o.a_min;
  const std::string why = "CalibrationOptions.a_max = 0.25: expected a finite first-order scale > a_min.";
  EXPECT_EQ(o.Validate(), why);
  int evaluations = 0;
  const CalibrationEvaluator never = [&](const WaveScales&) {
    ++evaluations;
    return CalibrationIterate{};
  };
  EXPECT_EQ(ThrownMessage([&] { CalibrateWith(never, CalibrationTarget{}, o); }), why);
  EXPECT_EQ(evaluations, 0);  // refused before the first simulation
  o = CalibrationOptions{};
  o.start.suction = -1.0;
  EXPECT_EQ(o.Validate(), "WaveScales.suction = -1: expected a finite scale >= 0.");
  o = CalibrationOptions{};
  o.start.first_order = 20.0;
  o.start.suction = 0.0;
  EXPECT_EQ(o.Validate(), "CalibrationOptions.start = {first_order 20 suction 0}: expected a point inside the "
                          "search box [a_min, a_max] x [0, b_max].");
}

TEST(ApproachSpec, ValidateNamesTheRule) {
  EXPECT_EQ(ApproachSpec{}.Validate(), "");
  ApproachSpec a;
  a.mean_from_s = a.t_end_s;
  EXPECT_EQ(a.Validate(), "ApproachSpec.t_end_s = 700: expected a finite run end in s after mean_from_s.");
  a = ApproachSpec{};
  a.rtol = 1.0;
  EXPECT_EQ(a.Validate(), "ApproachSpec.rtol = 1: expected a relative tolerance with 0 < rtol < 1.");
}

TEST(Protocol, ValidateNamesTheField) {
  EXPECT_EQ(Protocol{}.Validate(), "");
  Protocol p;
  p.max_steps = 0;
  EXPECT_EQ(p.Validate(), "Protocol.max_steps = 0: expected a positive step count.");
  p = Protocol{};
  p.envelope_pitch_deg = 35.0;
  EXPECT_EQ(p.Validate(),
            "Protocol.envelope_pitch_deg = 35: expected a pitch limit in deg with 0 < value < 35 (the wave "
            "table's range).");
}

TEST(Case, ValidateNamesTheCaseAndPassesOnTheRealisationsSentence) {
  Case c;
  c.name = "ss3_head";
  EXPECT_EQ(c.Validate(), "");
  c.sea_state = 5;
  EXPECT_EQ(c.Validate(), "Case.sea_state = 5: expected sea state 3 or 4.");
  c.sea_state = 3;
  c.scales.suction = -0.5;
  EXPECT_EQ(c.Validate(), "WaveScales.suction = -0.5: expected a finite scale >= 0.");
  c.scales.suction = 0.5;
  c.realisation.components = 0;
  EXPECT_EQ(c.Validate(), "RealisationOptions.components = 0: expected a number of wave components >= 1.");
}

}  // namespace
}  // namespace smc::periscope
