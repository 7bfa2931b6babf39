// The chapter's Table 18 claims (table18_claims.h) on hand-made results: each claim's
// verdict where the reproduction agrees with the thesis and where it does not.
#include "pipeline/compare/table18_claims.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smc::compare {
namespace {

const std::vector<SeaCase> kCases = {{"ss3_head", 3, Heading::kHead},
                                     {"ss3_beam", 3, Heading::kBeam},
                                     {"ss4_head", 4, Heading::kHead},
                                     {"ss4_beam", 4, Heading::kBeam}};

// Published and reproduced RMS per case; everything else missing.
std::vector<SchemeResult> Row(std::vector<double> published, std::vector<double> reproduced) {
  std::vector<SchemeResult> row(published.size());
  for (std::size_t c = 0; c < row.size(); ++c) {
    row[c].published_rms_ft = published[c];
    row[c].rms_ft = reproduced[c];
  }
  return row;
}

VariantRows Variant(const std::string& name) {
  VariantRows v;
  v.name = name;
  v.full_state_label = "fs_" + name;
  v.sliding_mode_label = "smc_" + name;
  // The thesis: full state far below sliding mode, beam and sea state 4 harder.
  v.full_state = Row({0.04, 0.1, 0.2, 0.3}, {0.9, 1.8, 2.0, 2.5});
  v.sliding_mode = Row({0.3, 1.5, 1.0, 7.0}, {1.1, 3.4, 3.0, 2.7});
  return v;
}

Table18Results Results() {
  Table18Results r;
  r.cases = kCases;
  r.variants = {Variant("basic"), Variant("feedforward"), Variant("integral")};
  r.mean_depth_tolerance_ft = 0.05;
  return r;
}

const Claim& Find(const std::vector<Claim>& claims, const std::string& what, const std::string& where) {
  for (const Claim& c : claims)
    if (c.what == what && c.where == where) return c;
  ADD_FAILURE() << "no claim '" << what << "' in " << where;
  static const Claim none;
  return none;
}

ClaimVerdict Verdict(const Claim& c) { return JudgeClaim(c.thesis, c.reproduced); }

TEST(Table18Claims, FullStateBelowSlidingModeAgreesAndDiffersByCase) {
  const std::vector<Claim> claims = Table18Claims(Results());
  // ss3_head: printed 0.04 < 0.3, reproduced 0.9 < 1.1.
  EXPECT_EQ(Verdict(Find(claims, "full state below sliding mode (basic)", "ss3_head")),
            ClaimVerdict::kAgrees);
  Table18Results r = Results();
  r.variants[1].full_state[2].rms_ft = 3.5;  // feedforward, ss4_head: full state now worse
  const std::vector<Claim> off = Table18Claims(r);
  EXPECT_EQ(Verdict(Find(off, "full state below sliding mode (feedforward)", "ss4_head")),
            ClaimVerdict::kDiffers);
  EXPECT_EQ(Verdict(Find(off, "full state below sliding mode (basic)", "ss4_head")),
            ClaimVerdict::kAgrees);
}

TEST(Table18Claims, SeaClaimsCompareTheNamedCasesOfOneRow) {
  const std::vector<Claim> claims = Table18Claims(Results());
  // smc row, sea state 4: printed 1.0 (head) < 7.0 (beam); reproduced 3.0 < 2.7 is false.
  EXPECT_EQ(Verdict(Find(claims, "beam seas harder than head (smc_basic)", "ss4")), ClaimVerdict::kDiffers);
  EXPECT_EQ(Verdict(Find(claims, "beam seas harder than head (smc_basic)", "ss3")), ClaimVerdict::kAgrees);
  // beam: printed 1.5 (ss3) < 7.0 (ss4); reproduced 3.4 > 2.7.
  EXPECT_EQ(Verdict(Find(claims, "sea state 4 harder than 3 (smc_integral)", "beam")), ClaimVerdict::kDiffers);
  EXPECT_EQ(Verdict(Find(claims, "sea state 4 harder than 3 (fs_integral)", "head")), ClaimVerdict::kAgrees);
  // Without the sea state 4 cases there is no sea state claim.
  Table18Results r = Results();
  r.cases = {kCases[0], kCases[1]};
  for (VariantRows& v : r.variants) {
    v.full_state.resize(2);
    v.sliding_mode.resize(2);
  }
  for (const Claim& c : Table18Claims(r)) EXPECT_EQ(c.what.find("sea state 4"), std::string::npos);
}

TEST(Table18Claims, AMissingPublishedCellOrAFailedRunIsNotChecked) {
  Table18Results r = Results();
  r.variants[0].sliding_mode[1].published_rms_ft = kMissing;  // unreadable in the OCR
  r.variants[2].full_state[0].rms_ft = kMissing;              // failed solve
  const std::vector<Claim> claims = Table18Claims(r);
  EXPECT_EQ(Verdict(Find(claims, "full state below sliding mode (basic)", "ss3_beam")), ClaimVerdict::kNotChecked);
  EXPECT_EQ(Verdict(Find(claims, "full state below sliding mode (integral)", "ss3_head")), ClaimVerdict::kNotChecked);
}

TEST(Table18Claims, OptimisationLowersFromTheTablesAndPairedOverRealisations) {
  Table18Results r = Results();
  SchemeResult& s = r.variants[0].sliding_mode[0];
  s.published_initial_rms_ft = 4.75;
  s.published_optimised_rms_ft = 0.42;
  s.initial_rms_ft = 4.0;
  s.rms_ft = 1.6;
  s.realisations_paired_ratio = 1.2;  // over the realisations the optimum is worse
  const std::vector<Claim> claims = Table18Claims(r);
  const Claim& lowers = Find(claims, "optimisation lowers the RMS error (smc_basic)", "ss3_head");
  EXPECT_EQ(Verdict(lowers), ClaimVerdict::kAgrees);
  EXPECT_EQ(JudgeClaim(lowers.thesis, lowers.over_realisations), ClaimVerdict::kDiffers);
  s.rms_ft = 4.5;  // the reproduced optimum no better than its start
  EXPECT_EQ(Verdict(Find(Table18Claims(r), "optimisation lowers the RMS error (smc_basic)", "ss3_head")),
            ClaimVerdict::kDiffers);
}

TEST(Table18Claims, FullStateOptimisationIsASelfCheckOnly) {
  Table18Results r = Results();
  r.variants[0].full_state[0].initial_rms_ft = 2.0;
  r.variants[0].full_state[0].published_initial_rms_ft = 9.0;  // ignored: not a claim
  const Claim& c = Find(Table18Claims(r), "optimisation lowers the RMS error (fs_basic, rebuilt)", "ss3_head");
  EXPECT_FALSE(c.counted);
  EXPECT_FALSE(c.thesis.has_value());
  EXPECT_EQ(c.reproduced, std::optional<bool>(true));  // 0.9 < 2.0
  EXPECT_FALSE(c.over_realisations.has_value());
}

TEST(Table18Claims, MeanDepthRemovedOnlyWhereTheTableClaimsIt) {
  Table18Results r = Results();
  VariantRows& ff = r.variants[1];
  ff.claims_mean_depth = true;
  ff.z_cmd_ft = 100.0;
  ff.sliding_mode[0].published_mean_depth_ft = 100.01;
  ff.sliding_mode[0].mean_depth_ft = 100.04;              // within 0.05: agrees
  ff.sliding_mode[1].published_mean_depth_ft = 100.0;
  ff.sliding_mode[1].mean_depth_ft = 99.9;                // 0.1 off: differs
  ff.sliding_mode[1].realisations_mean_depth_ft = 100.02;  // the mean over the seas: agrees
  const std::vector<Claim> claims = Table18Claims(r);
  const std::string what = "mean depth error removed, abs(mean - command) <= 0.05 ft (smc_feedforward)";
  EXPECT_EQ(Verdict(Find(claims, what, "ss3_head")), ClaimVerdict::kAgrees);
  const Claim& beam = Find(claims, what, "ss3_beam");
  EXPECT_EQ(Verdict(beam), ClaimVerdict::kDiffers);
  EXPECT_EQ(JudgeClaim(beam.thesis, beam.over_realisations), ClaimVerdict::kAgrees);
  EXPECT_EQ(Verdict(Find(claims, what, "ss4_head")), ClaimVerdict::kNotChecked);  // nothing printed
  for (const Claim& c : claims)  // the basic table claims nothing about the mean depth
    if (c.what.find("mean depth") != std::string::npos) {
      EXPECT_EQ(c.what.find("smc_basic"), std::string::npos);
    }
}

TEST(Table18Claims, EveryClaimOnceInPrintedOrder) {
  Table18Results r = Results();
  r.variants[1].claims_mean_depth = r.variants[2].claims_mean_depth = true;
  const std::vector<Claim> claims = Table18Claims(r);
  // 4 cases x 3 variants full state vs sliding mode, 6 rows x 4 sea claims, 12 lowers,
  // 12 self-checks, 2 variants x 4 cases mean depth.
  EXPECT_EQ(claims.size(), 12u + 24u + 12u + 12u + 8u);
  EXPECT_EQ(claims.front().what, "full state below sliding mode (basic)");
  EXPECT_EQ(claims[1].what, "full state below sliding mode (feedforward)");  // variants, then cases
  EXPECT_EQ(claims[12].what, "beam seas harder than head (fs_basic)");
  EXPECT_EQ(claims[16].what, "beam seas harder than head (smc_basic)");
  EXPECT_EQ(CountClaims(claims, false).total + CountClaims(claims, false).not_checked, 56);
}

TEST(Table18Claims, CasesAcrossSeasAreFoundBySeaStateAndHeadingNotByName) {
  // The same cases under other names give the same claims across
  // cases, worded by sea state and heading; a case in neither head nor beam seas takes no part.
  Table18Results r = Results();
  r.cases = {{"A", 3, Heading::kHead}, {"B", 3, Heading::kBeam}, {"C", 4, Heading::kHead},
             {"D", 4, Heading::kBeam}};
  const std::vector<Claim> renamed = Table18Claims(r), named = Table18Claims(Results());
  for (const auto& [what, where] : std::vector<std::pair<std::string, std::string>>{
           {"beam seas harder than head (smc_basic)", "ss3"},
           {"beam seas harder than head (fs_integral)", "ss4"},
           {"sea state 4 harder than 3 (smc_feedforward)", "head"},
           {"sea state 4 harder than 3 (fs_basic)", "beam"}}) {
    EXPECT_EQ(Find(renamed, what, where).reproduced, Find(named, what, where).reproduced) << what << " " << where;
    EXPECT_EQ(Find(renamed, what, where).thesis, Find(named, what, where).thesis) << what << " " << where;
  }
  r.cases[3].heading.reset();  // D: quartering seas, say
  int beam_ss4 = 0, ss4_beam = 0;
  for (const Claim& c : Table18Claims(r)) {
    beam_ss4 += c.what.rfind("beam seas harder", 0) == 0 && c.where == "ss4";
    ss4_beam += c.what.rfind("sea state 4 harder", 0) == 0 && c.where == "beam";
  }
  EXPECT_EQ(beam_ss4, 0);
  EXPECT_EQ(ss4_beam, 0);
  EXPECT_STREQ(ToString(Heading::kBeam), "beam");
}

}  // namespace
}  // namespace smc::compare
