// The small shared pieces of pipeline/common/ that had no test of their own: messages made
// one line (one_line.h), the parallel map (parallel_map.h), the unit constants (units.h), the
// bad-input error (input_error.h) and the resource estimates (resource_bounds.h).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/common/address_space.h"
#include "pipeline/common/input_error.h"
#include "pipeline/common/one_line.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/common/resource_bounds.h"
#include "pipeline/common/units.h"

namespace smc {
namespace {

TEST(AddressSpace, LlvmpipeThreadsFollowLpNumThreadsOrTheCpusUpTo32) {
  EXPECT_EQ(LlvmpipeThreads(nullptr, 2), 2u);
  EXPECT_EQ(LlvmpipeThreads(nullptr, 96), 32u);
  EXPECT_EQ(LlvmpipeThreads(nullptr, -1), 1u);  // sysconf failed: at least one
  EXPECT_EQ(LlvmpipeThreads("8", 2), 8u);
  EXPECT_EQ(LlvmpipeThreads("0", 2), 0u);
  EXPECT_EQ(LlvmpipeThreads("64", 2), 32u);
  EXPECT_EQ(LlvmpipeThreads("", 4), 4u);
  EXPECT_EQ(LlvmpipeThreads("eight", 4), 4u);  // not a number: Mesa's default
  EXPECT_EQ(LlvmpipeThreads("-3", 4), 4u);
}

TEST(AddressSpace, TheFirstFigureNeedsMoreWithEachRasteriserThread) {
  // Measured: 518, 650, 938 and 1185 MiB with 1, 2, 4 and 8 threads (address_space.h).
  const double measured_mib[] = {518, 650, 938, 1185};
  const unsigned threads[] = {1, 2, 4, 8};
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(static_cast<double>(OsMesaFirstFigureAddressSpace(threads[i]) >> 20), measured_mib[i]) << threads[i];
  }
  EXPECT_EQ(OsMesaFirstFigureAddressSpace(3) - OsMesaFirstFigureAddressSpace(2), kOsMesaPerThreadAddressSpace);
}

TEST(OneLine, FoldsWhitespaceRemovesAddressesAndCuts) {
  EXPECT_EQ(OneLine("  solver\n\tfailed:   step  \r\n"), "solver failed: step");
  EXPECT_EQ(OneLine("block 0x55d4c0ffee12 has size 3"), "block 0x... has size 3");
  EXPECT_EQ(OneLine("0x1234567 is short"), "0x1234567 is short");  // 7 hex digits: kept
  EXPECT_EQ(OneLine("abcdefghij", 8), "abcde...");
  EXPECT_EQ(OneLine("abcdefgh", 8), "abcdefgh");
}

TEST(OneLine, AsOneLineKeepsAPlainLineAndFoldsOthers) {
  const std::string plain = "a  plain   line";  // inner spaces kept when nothing else is wrong
  EXPECT_EQ(AsOneLine(plain), plain);
  EXPECT_EQ(AsOneLine("two\nlines"), "two lines");
  EXPECT_EQ(AsOneLine("at 0xdeadbeef00"), "at 0x...");
}

TEST(OneLine, RemoveAddressesWalksAJsonTreeAndKeepsLineBreaks) {
  nlohmann::json j = {{"message", "first\nat 0x7ffc12345678"},
                      {"list", {"0xabcdef0123", 3, "plain"}}};
  RemoveAddresses(j);
  EXPECT_EQ(j.at("message"), "first\nat 0x...");
  EXPECT_EQ(j.at("list").at(0), "0x...");
  EXPECT_EQ(j.at("list").at(1), 3);
  EXPECT_EQ(j.at("list").at(2), "plain");
}

TEST(ParallelMap, ResultsInInputOrderOnAnyThreadCount) {
  std::vector<int> items(37);
  for (int i = 0; i < 37; ++i) items[i] = i;
  auto square = [](int i) { return i * i; };
  const std::vector<int> one = ParallelMap(items, 1, square);
  ASSERT_EQ(one.size(), items.size());
  for (int i = 0; i < 37; ++i) EXPECT_EQ(one[i], i * i);
  EXPECT_EQ(ParallelMap(items, 4, square), one);
  EXPECT_EQ(ParallelMap(items, 64, square), one);  // more threads than items
  EXPECT_TRUE(ParallelMap(std::vector<int>{}, 3, square).empty());
}

TEST(ParallelMap, AnItemsExceptionReachesTheCallerAfterTheOthersRan) {
  std::vector<int> items = {0, 1, 2, 3, 4, 5};
  std::vector<int> ran(items.size(), 0);
  auto f = [&](int i) {
    ran[i] = 1;
    if (i == 3) throw std::runtime_error("item 3 failed");
    return i;
  };
  try {
    ParallelMap(items, 2, f);
    FAIL() << "the exception of item 3 was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 3 failed");
  }
  for (int r : ran) EXPECT_EQ(r, 1);
}

TEST(Units, ConstantsAreTheirDefinitions) {
  EXPECT_EQ(units::kDegToRad, std::numbers::pi / 180.0);
  EXPECT_EQ(units::kRadToDeg, 180.0 / std::numbers::pi);
  EXPECT_NEAR(90.0 * units::kDegToRad, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(units::kRadToDeg * units::kDegToRad, 1.0, 1e-15);
  EXPECT_NEAR(0.3048 * units::kFeetPerMetre, 1.0, 1e-15);  // the international foot
  EXPECT_NEAR(units::kFeetPerMetre, 3.28083989501, 1e-11);
  // g0 = 9.80665 m/s^2 in feet, to the models file's three decimals (not another g).
  EXPECT_NEAR(units::kStandardGravityFtS2, 9.80665 * units::kFeetPerMetre, 5e-4);
}

TEST(InputError, MessageNamesFileLineKeyAndWhatWasExpected) {
  const InputError e("scenarios/table13.yaml", "steady_state.eta", 12, "a positive gain");
  EXPECT_EQ(std::string(e.what()), "scenarios/table13.yaml:12: key 'steady_state.eta': a positive gain");
  EXPECT_EQ(e.file(), "scenarios/table13.yaml");
  EXPECT_EQ(e.key(), "steady_state.eta");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.expected(), "a positive gain");
  EXPECT_EQ(std::string(InputError("", "", 0, "a map").what()), "<input>: key '<root>': a map");
}

TEST(ResourceBounds, RunEstimateCountsSamplesStepsAndBytes) {
  const RunEstimate e = EstimateRun(100.0, 0.5, 0.25, 3);
  EXPECT_DOUBLE_EQ(e.samples_per_run, 201.0);
  EXPECT_DOUBLE_EQ(e.min_steps_per_run, 400.0);
  EXPECT_DOUBLE_EQ(e.bytes, 201.0 * 3 * kBytesPerSample);
  EXPECT_DOUBLE_EQ(EstimateRun(100.0, 0.5, 0.0, 0).min_steps_per_run, 0.0);  // no step bound
  EXPECT_DOUBLE_EQ(EstimateRun(100.0, 0.5, 0.0, 0).bytes, 201.0 * kBytesPerSample);
}

TEST(ResourceBounds, LimitsScaleWithLimitSamples) {
  RunLimits l;
  EXPECT_DOUBLE_EQ(l.bytes(), kLimitBytes);
  EXPECT_DOUBLE_EQ(l.ensemble_samples(), 1e10);
  l.samples = 2e6;
  EXPECT_DOUBLE_EQ(l.bytes(), 2.0 * kLimitBytes);
  EXPECT_DOUBLE_EQ(l.ensemble_samples(), 2e10);
}

TEST(ResourceBounds, EnsembleSizeProblemIsEmptyWithinAndSaysTheEstimateBeyond) {
  const RunLimits l;
  EXPECT_EQ(EnsembleSizeProblem(l, 100.0, 0.5, 1000, 6), "");
  const std::string why = EnsembleSizeProblem(l, 1000.0, 0.01, 100000, 4);
  EXPECT_EQ(why,
            "an ensemble of at most 1e+10 output samples in all and 2 GiB (both follow the "
            "simulation's limit_samples); this one needs 4.00004e+10 samples (100000 members x "
            "4 runs x 100001 samples per run), about 2.12193 GiB");
}

}  // namespace
}  // namespace smc
