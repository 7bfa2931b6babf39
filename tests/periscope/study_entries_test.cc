// Realisation spreads and replicate searches in the result store (periscope/study_codec.cc,
// session_entries.h, periscope/session_store.h): the codec gives every field back (doubles bit
// for bit, NaN as NaN) and its own text byte for byte; a stored spread or search is taken back by
// another Session and equals a recomputed one; a corrupted or truncated entry is recomputed (and
// replaced); another value of any key field is another entry; a report computed with reused
// spreads and searches equals one computed without the store.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "pipeline/periscope/session.h"
#include "pipeline/runner/job.h"
#include "pipeline/periscope/session_codec.h"
#include "pipeline/periscope/session_entries.h"
#include "tests/runner/reduced_scenarios.h"
#include "tests/support/counting_store.h"
#include "tests/support/periscope_fixtures.h"
#include "tests/support/scratch_dir.h"

namespace smc::periscope::study_entries_test {
namespace {
namespace fs = std::filesystem;
using runner::JobOutput;
using runner::RunJob;
using test_support::CheapSea;
using test_support::CheapSetup;
using test_support::Model6kt;

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

struct Stored {
  test_support::ScratchDir dir;
  SessionEntries entries;
  explicit Stored(const std::string& name)
      : dir("study_entries_" + name), entries(store::Store::Open(dir.path().string())) {}
};

Design Initial() {
  Design d = EmptyDesign(Scheme::kSmcBasic);
  d.S_lower << -0.2, 0.1, 0.02, -0.03;
  d.eta = {0.05, 0.05};
  d.trim = {2.0, 1.0};
  return d;
}
Protocol Short() { return CheapSetup(3, 1e-4).search; }

void ExpectSameSpread(const Spread& a, const Spread& b) {
  EXPECT_EQ(a.n, b.n);
  for (auto f :
       {&Spread::mean, &Spread::sd, &Spread::min, &Spread::p10, &Spread::p90, &Spread::max})
    EXPECT_EQ(Bits(a.*f), Bits(b.*f)) << a.*f << " " << b.*f;
}

// Every field of two spreads, doubles bit for bit.
void ExpectSameDesignSpread(const DesignSpread& a, const DesignSpread& b) {
  ASSERT_EQ(a.members.size(), b.members.size());
  for (std::size_t j = 0; j < a.members.size(); ++j)
    for (auto f :
         {&ErrorMetrics::mean_depth_ft, &ErrorMetrics::rms_error_ft, &ErrorMetrics::max_error_ft})
      EXPECT_EQ(Bits(a.members[j].*f), Bits(b.members[j].*f)) << j;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.failed, b.failed);
  ExpectSameSpread(a.mean_depth_ft, b.mean_depth_ft);
  ExpectSameSpread(a.rms_error_ft, b.rms_error_ft);
  ExpectSameSpread(a.max_error_ft, b.max_error_ft);
}

// Every field of two searches, doubles bit for bit.
void ExpectSameSearch(const ReplicateSearch& a, const ReplicateSearch& b) {
  EXPECT_EQ(a.protocol, b.protocol);
  EXPECT_EQ(a.replicate, b.replicate);
  EXPECT_EQ(a.stream_seed, b.stream_seed);
  EXPECT_EQ(a.ok, b.ok);
  for (auto f : {&ReplicateSearch::first_draw_rms_ft, &ReplicateSearch::best_seen_rms_ft,
                 &ReplicateSearch::ratio, &ReplicateSearch::scaled_distance})
    EXPECT_EQ(Bits(a.*f), Bits(b.*f)) << a.*f << " " << b.*f;
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.best_seen_index, b.best_seen_index);
  EXPECT_EQ(a.best_seen_seed, b.best_seen_seed);
  ASSERT_EQ(a.best_seen_x.size(), b.best_seen_x.size());
  for (std::size_t i = 0; i < a.best_seen_x.size(); ++i)
    EXPECT_EQ(Bits(a.best_seen_x[i]), Bits(b.best_seen_x[i]));
  EXPECT_EQ(a.status, b.status);
}

// A spread with every kind of number: a failed member (NaN), -0, infinities, subnormals.
DesignSpread OddSpread() {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  DesignSpread d;
  d.members = {{55.123456789012345, 1.0 / 3.0, -0.0}, {nan, nan, nan}, {5e-324, inf, -inf}};
  d.status = {"ok", "diverged: step size below the minimum", "ok"};
  d.failed = 1;
  d.mean_depth_ft = {
      2, 0.1, nan, -0.0, 2.2250738585072014e-308, inf, std::numeric_limits<double>::max()};
  d.rms_error_ft = {0, nan, nan, nan, nan, nan, nan};
  d.max_error_ft = {1, 123456789.12345678, nan, 1e-300, 1e300, -1e-300, 7.0};
  return d;
}

ReplicateSearch OddSearch() {
  ReplicateSearch r;
  r.protocol = SeaPerEvaluation::kRedraw;
  r.replicate = 7;
  r.stream_seed = std::numeric_limits<std::uint64_t>::max();
  r.ok = true;
  r.first_draw_rms_ft = 1.0 / 3.0;
  r.best_seen_rms_ft = 0.1;
  r.ratio = std::nan("");
  r.scaled_distance = -0.0;
  r.evaluations = 12;
  r.best_seen_index = 11;
  r.best_seen_seed = 0x8000000000000001ull;
  r.best_seen_x = {5e-324, -1.7976931348623157e308, 0.30000000000000004};
  r.status = "NLOPT_MAXEVAL_REACHED";
  return r;
}

TEST(StudyCodec, ASpreadComesBackFieldByFieldAndItsTextByteForByte) {
  for (const DesignSpread& d :
       {OddSpread(), EvaluateSpread(Model6kt(), {CheapSea(0), CheapSea(1)}, Initial(), Short(),
                                    ObjectiveKind::kRmsAboutMean)}) {
    std::string why;
    const std::optional<DesignSpread> back = DecodeDesignSpread(EncodeDesignSpread(d), &why);
    ASSERT_TRUE(back) << why;
    ExpectSameDesignSpread(*back, d);
    EXPECT_EQ(EncodeDesignSpread(*back), EncodeDesignSpread(d));
  }
}

TEST(StudyCodec, AReplicateSearchComesBackFieldByFieldAndItsTextByteForByte) {
  Session session;
  for (const ReplicateSearch& r :
       {OddSearch(), RunReplicate(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4),
                                  SeaPerEvaluation::kFixed, 1, session)}) {
    std::string why;
    const std::optional<ReplicateSearch> back =
        DecodeReplicateSearch(EncodeReplicateSearch(r), &why);
    ASSERT_TRUE(back) << why;
    ExpectSameSearch(*back, r);
    EXPECT_EQ(EncodeReplicateSearch(*back), EncodeReplicateSearch(r));
  }
}

// `text` with the first `from` replaced by `to`.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(StudyCodec, ABadValueIsRefusedWithTheFieldNamed) {
  const std::string spread = EncodeDesignSpread(OddSpread()),
                    search = EncodeReplicateSearch(OddSearch());
  std::string why;
  EXPECT_FALSE(DecodeDesignSpread(spread.substr(0, spread.size() / 2), &why));  // truncated
  EXPECT_NE(why.find("not JSON"), std::string::npos) << why;
  EXPECT_FALSE(DecodeDesignSpread(Replaced(spread, "\"failed\":1", "\"failed\":4"), &why));
  EXPECT_NE(why.find("failed"), std::string::npos) << why;
  EXPECT_FALSE(DecodeDesignSpread(Replaced(spread, "\"ok\",", ""), &why));  // a status fewer
  EXPECT_NE(why.find("status"), std::string::npos) << why;
  EXPECT_FALSE(
      DecodeDesignSpread(Replaced(spread, "\"rms_error_ft\":[0,", "\"rms_error_ft\":[0.5,"), &why));
  EXPECT_NE(why.find("rms_error_ft"), std::string::npos) << why;
  EXPECT_FALSE(DecodeReplicateSearch(
      Replaced(search, "\"best_seen_index\":11", "\"best_seen_index\":12"), &why));
  EXPECT_NE(why.find("best_seen_index"), std::string::npos) << why;
  EXPECT_FALSE(DecodeReplicateSearch(Replaced(search, "\"protocol\":1", "\"protocol\":2"), &why));
  EXPECT_NE(why.find("protocol"), std::string::npos) << why;
  EXPECT_FALSE(DecodeReplicateSearch(Replaced(search, "\"ok\":true", "\"ok\":1"), &why));
  EXPECT_FALSE(DecodeReplicateSearch(spread, &why));  // a spread is not a search
  EXPECT_FALSE(DecodeDesignSpread(search, &why));
  EXPECT_FALSE(DecodeDesignSpread("{}", &why));
}

std::vector<SeaCase> Members(Session& s) {
  return s.SpreadMembers(Model6kt(), CheapSea(0), SpreadOptions{2, 1000});
}

TEST(StudyEntries, AStoredSpreadAndSearchAreTakenBackAndEqualRecomputedOnes) {
  Stored st("taken_back");
  ReplicateOptions options;
  options.replicates = 2;
  options.protocols = {SeaPerEvaluation::kFixed};
  DesignSpread first_spread;
  ReplicateStudy first_study;
  {
    Session a;
    a.UseStore(&st.entries);
    first_spread =
        a.Spread(Model6kt(), Members(a), Initial(), Short(), ObjectiveKind::kRmsAboutMean);
    first_study = a.Replicates(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4), options);
  }
  for (const bool with_store : {true, false}) {  // another process in effect; then no store
    Session b;
    const test_support::CountingStore counting(st.entries);
    if (with_store) b.UseStore(&counting);
    ExpectSameDesignSpread(
        b.Spread(Model6kt(), Members(b), Initial(), Short(), ObjectiveKind::kRmsAboutMean),
        first_spread);
    const ReplicateStudy& study =
        b.Replicates(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4), options);
    ASSERT_EQ(study.protocols.size(), 1u);
    ASSERT_EQ(study.protocols[0].searches.size(), 2u);
    for (int r = 0; r < 2; ++r)
      ExpectSameSearch(study.protocols[0].searches[r], first_study.protocols[0].searches[r]);
    ExpectSameSpread(study.protocols[0].ratio, first_study.protocols[0].ratio);
    EXPECT_EQ(counting.spreads(), with_store ? 1 : 0);
    EXPECT_EQ(counting.searches(), with_store ? 1 : 0);  // r = 1; r = 0 is the stored optimum
  }
}

TEST(StudyEntries, TheSessionReturnsWhatTheStoreHolds) {
  Stored st("planted");
  Session s;
  const std::vector<SeaCase> members = Members(s);
  st.entries.Keep(SpreadKey(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean),
                  OddSpread());
  ReplicateSearch planted = OddSearch();
  planted.protocol = SeaPerEvaluation::kFixed;
  planted.replicate = 1;
  st.entries.Keep(ReplicateKey(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4),
                               SeaPerEvaluation::kFixed, 1),
                  planted);
  s.UseStore(&st.entries);
  ExpectSameDesignSpread(
      s.Spread(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean), OddSpread());
  ExpectSameSearch(RunReplicate(Model6kt(), CheapSea(0), Initial(), CheapSetup(3, 1e-4),
                                SeaPerEvaluation::kFixed, 1, s),
                   planted);
  // The same spread under another objective is another entry: computed.
  EXPECT_EQ(s.Spread(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutCommand)
                .members.size(),
            2u);
  EXPECT_EQ(
      s.Spread(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutCommand).status[1],
      "ok");
}

// The file of the entry of `key` in `st`.
fs::path EntryFile(const Stored& st, const std::string& key) {
  const std::string store_key = SessionEntries::StoreKey(key);
  return st.dir.path() / "entries" / store_key.substr(0, 2) / store_key;
}

TEST(StudyEntries, ACorruptedOrTruncatedEntryIsRecomputedAndReplaced) {
  Stored st("corrupted");
  Session fresh;
  const std::vector<SeaCase> members = Members(fresh);
  const std::string key =
      SpreadKey(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean);
  const DesignSpread recomputed =
      fresh.Spread(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean);
  for (int damage = 0; damage < 3; ++damage) {
    if (damage == 2) {
      st.entries.Put(key, "{\"members\":[]}");  // an entry whose value does not decode
    } else {
      Session s;
      s.UseStore(&st.entries);
      s.Spread(Model6kt(), Members(s), Initial(), Short(), ObjectiveKind::kRmsAboutMean);
      const fs::path file = EntryFile(st, key);
      ASSERT_TRUE(fs::exists(file));
      std::ifstream in(file, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), {});
      in.close();
      std::ofstream(file, std::ios::binary | std::ios::trunc)
          << (damage == 0 ? bytes.substr(0, bytes.size() - 9) : bytes + "x");  // torn, or grown
    }
    DesignSpread probe;
    EXPECT_FALSE(st.entries.Find(key, &probe)) << damage;
    Session s;
    s.UseStore(&st.entries);
    ExpectSameDesignSpread(
        s.Spread(Model6kt(), Members(s), Initial(), Short(), ObjectiveKind::kRmsAboutMean),
        recomputed);
    ASSERT_TRUE(st.entries.Find(key, &probe)) << damage;  // replaced by the recomputed one
    ExpectSameDesignSpread(probe, recomputed);
  }
}

TEST(StudyEntries, AnotherValueOfAnyKeyFieldMisses) {
  Stored st("key_fields");
  Session s;
  const std::vector<SeaCase> members = Members(s);
  st.entries.Keep(SpreadKey(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean),
                  OddSpread());
  const OptimisationSetup setup = CheapSetup(3, 1e-4);
  st.entries.Keep(
      ReplicateKey(Model6kt(), CheapSea(0), Initial(), setup, SeaPerEvaluation::kFixed, 1),
      OddSearch());
  DesignSpread spread;
  ReplicateSearch search;
  ASSERT_TRUE(st.entries.Find(
      SpreadKey(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutMean), &spread));
  ASSERT_TRUE(st.entries.Find(
      ReplicateKey(Model6kt(), CheapSea(0), Initial(), setup, SeaPerEvaluation::kFixed, 1),
      &search));
  SuboffModel model = Model6kt();
  model.A(1, 1) *= 1.0 + 1e-12;
  std::vector<SeaCase> reseeded = members;
  reseeded[1].spec.realisation.seed += 1;
  std::vector<SeaCase> rescaled = members;
  rescaled[0].spec.scales.suction *= 1.0 + 1e-12;
  Design design = Initial();
  design.eta[1] += 1e-9;
  Protocol protocol = Short();
  protocol.rtol *= 0.5;
  const ObjectiveKind o = ObjectiveKind::kRmsAboutMean;
  for (const std::string& k :
       {SpreadKey(model, members, Initial(), Short(), o),
        SpreadKey(Model6kt(), reseeded, Initial(), Short(), o),
        SpreadKey(Model6kt(), rescaled, Initial(), Short(), o),
        SpreadKey(Model6kt(), {members[0]}, Initial(), Short(), o),
        SpreadKey(Model6kt(), members, design, Short(), o),
        SpreadKey(Model6kt(), members, Initial(), protocol, o),
        SpreadKey(Model6kt(), members, Initial(), Short(), ObjectiveKind::kRmsAboutCommand)})
    EXPECT_FALSE(st.entries.Find(k, &spread)) << k.substr(0, 80);
  OptimisationSetup more = setup;
  more.options.max_evaluations = 4;
  OptimisationSetup searched = setup;
  searched.search.rtol *= 0.5;
  SeaCase sea = CheapSea(0);
  sea.spec.realisation.seed += 1;
  for (const std::string& k :
       {ReplicateKey(model, CheapSea(0), Initial(), setup, SeaPerEvaluation::kFixed, 1),
        ReplicateKey(Model6kt(), sea, Initial(), setup, SeaPerEvaluation::kFixed, 1),
        ReplicateKey(Model6kt(), CheapSea(0), design, setup, SeaPerEvaluation::kFixed, 1),
        ReplicateKey(Model6kt(), CheapSea(0), Initial(), more, SeaPerEvaluation::kFixed, 1),
        ReplicateKey(Model6kt(), CheapSea(0), Initial(), searched, SeaPerEvaluation::kFixed, 1),
        ReplicateKey(Model6kt(), CheapSea(0), Initial(), setup, SeaPerEvaluation::kRedraw, 1),
        ReplicateKey(Model6kt(), CheapSea(0), Initial(), setup, SeaPerEvaluation::kFixed, 2)})
    EXPECT_FALSE(st.entries.Find(k, &search)) << k.substr(0, 80);
}

// A reduced Table 15 (one case, short protocols, 6 evaluations, 3 realisations, 2 replicates per
// protocol), as in optimisation_job_test.cc.
std::string ReducedTable() {
  using test_support::kReducedProtocol;
  const std::string root = SMC_SOURCE_ROOT, design =
                                                "{S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], "
                                                "eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]";
  return "name: t15_store\nkind: optimisation\ndescription: reduced Table 15\nmodel: " + root +
         "/models/suboff_6kt.yaml\nreference: " + root +
         "/reference/thesis_tables.yaml\ntable: 15\nscheme: smc_basic\n"
         "waves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
         "calibration:\n  protocol:" +
         kReducedProtocol +
         "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
         "  designs:\n    ss3_head: " +
         design +
         ", mean_depth_ft: 53.46, rms_error_ft: 1.48}\n"
         "optimisation:\n  objective: rms_about_mean\n  max_real_eigenvalue: -0.01\n  "
         "search_protocol:" +
         kReducedProtocol + "  reporting_protocol:" + kReducedProtocol +
         "  max_evaluations: 6\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: "
         "2\n"
         "realisation_spread:\n  realisations: 3\n  seed_stride: 1000\n"
         "replicates:\n  count: 2\n  protocols: [fixed, redraw]\n"
         "initial_designs:\n  ss3_head: " +
         design + "}\n";
}

// What a report says (its table.md body and result.json's numbers; the provenance holds timings).
std::string Said(JobOutput o) {
  o.result.erase("provenance");
  return o.markdown + "\n" + o.result.dump(1);
}

TEST(StudyEntries, AReportComputedWithReusedSpreadsAndSearchesEqualsARecomputedOne) {
  Stored st("report");
  const fs::path file =
      test_support::WriteScenario("study_entries_report", "t15_store.yaml", ReducedTable());
  const scenario::Scenario s = scenario::LoadScenario(file.string());
  std::string first;
  {
    Session a;
    a.UseStore(&st.entries);
    first = Said(RunJob(s, a));
  }
  Session b;  // another process in effect: the spreads and searches from the store
  const test_support::CountingStore counting(st.entries);
  b.UseStore(&counting);
  EXPECT_EQ(Said(RunJob(s, b)), first);
  EXPECT_GE(counting.spreads(), 3);   // the initial, optimised and printed designs' spreads
  EXPECT_EQ(counting.searches(), 2);  // r = 1 under fixed and redraw
  EXPECT_EQ(Said(RunJob(s)), first);  // no store: everything recomputed
}

}  // namespace
}  // namespace smc::periscope::study_entries_test
