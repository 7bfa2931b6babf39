// The option structs of waves/ follow the one validation convention (docs/conventions.md):
// `std::string Validate() const` is "" when valid, otherwise the sentence that names the field,
// its value and the rule, and the function that takes the options throws that sentence.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "pipeline/common/units.h"
#include "tests/support/thrown_message.h"
#include "pipeline/waves/sea_spectrum.h"
#include "pipeline/waves/wave_field.h"

namespace smc::waves {
namespace {

// The message of the std::invalid_argument a call throws ("" when it throws none).
template <typename F>
std::string ThrownMessage(F f) { return test_support::InvalidArgumentText(f); }

TEST(SeaState, ValidateNamesTheFieldAndRealiseSeaReportsIt) {
  EXPECT_EQ(SeaStateByNumber(3).Validate(), "");
  const SeaState flat{0, 0.0, 7.5};
  const std::string why = "SeaState.hs_m = 0: expected a finite significant height > 0 in m.";
  EXPECT_EQ(flat.Validate(), why);
  EXPECT_EQ(ThrownMessage([&] { RealiseSea(flat, RealisationOptions{}, units::kStandardGravityFtS2); }), why);
  const SeaState no_period{0, 1.0, NAN};
  EXPECT_EQ(no_period.Validate(),
            "SeaState.modal_period_s = nan: expected a finite modal period > 0 in s.");
}

TEST(RealisationOptions, ValidateNamesTheFieldAndRealiseSeaReportsIt) {
  EXPECT_EQ(RealisationOptions{}.Validate(), "");
  RealisationOptions o;
  o.band_high_over_peak = o.band_low_over_peak;
  const std::string why =
      "RealisationOptions.band_high_over_peak = 0.5: expected a finite upper band edge omega_hi / omega_p "
      "above band_low_over_peak.";
  EXPECT_EQ(o.Validate(), why);
  EXPECT_EQ(ThrownMessage([&] { RealiseSea(SeaStateByNumber(3), o, units::kStandardGravityFtS2); }), why);
  o = RealisationOptions{};
  o.jitter_fraction = 1.5;
  EXPECT_EQ(o.Validate(), "RealisationOptions.jitter_fraction = 1.5: expected a fraction in [0, 1].");
}

TEST(WaveFieldOptions, ValidateNamesTheFieldOrTheRealisations) {
  EXPECT_EQ(WaveFieldOptions{}.Validate(), "");
  WaveFieldOptions o;
  o.second_order_stations = 48;
  EXPECT_EQ(o.Validate(), "WaveFieldOptions.second_order_stations = 48: expected an odd number of stations >= 3.");
  o = WaveFieldOptions{};
  o.suction_scale = -1.0;
  EXPECT_EQ(o.Validate(), "WaveFieldOptions.suction_scale = -1: expected a finite scale >= 0.");
  o = WaveFieldOptions{};
  o.realisation.components = 0;
  EXPECT_EQ(o.Validate(), "RealisationOptions.components = 0: expected a number of wave components >= 1.");
}

}  // namespace
}  // namespace smc::waves
