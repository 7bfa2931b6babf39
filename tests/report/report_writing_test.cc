// Report writing: the Markdown and CSV tables (markdown.h), the one JSON number encoding and
// its inverse (json_number.h), and the number-text helpers of messages and prose
// (number_text.h). Every expectation is the exact text a report would hold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "pipeline/report/json_number.h"
#include "pipeline/report/markdown.h"
#include "pipeline/common/number_text.h"

namespace smc::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ReportTable, MarkdownHasAHeaderARuleAndOneLinePerRow) {
  Table t({"case", "RMS (ft)"});
  t.Row({"ss3_head", "1.48"});
  t.Row({"ss4_beam", "failed"});
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.Markdown(),
            "| case | RMS (ft) |\n"
            "|---|---|\n"
            "| ss3_head | 1.48 |\n"
            "| ss4_beam | failed |\n");
}

TEST(ReportTable, CsvQuotesOnlyCellsThatNeedItAndDoublesQuotes) {
  Table t({"label", "text"});
  t.Row({"plain", "a, b"});
  t.Row({"quote", "say \"hi\""});
  EXPECT_EQ(t.Csv(),
            "label,text\n"
            "plain,\"a, b\"\n"
            "quote,\"say \"\"hi\"\"\"\n");
}

TEST(ReportTable, MultiLineCellsAndAddressesBecomeOneLineInBothForms) {
  Table t({"status"});
  t.Row({"solver failed:\n  block 0x55d4c0ffee12 invalid"});
  EXPECT_EQ(t.Markdown(), "| status |\n|---|\n| solver failed: block 0x... invalid |\n");
  EXPECT_EQ(t.Csv(), "status\nsolver failed: block 0x... invalid\n");
}

TEST(ReportTable, EmptyTableIsItsHeader) {
  const Table t({"a", "b"});
  EXPECT_EQ(t.size(), 0u);
  EXPECT_EQ(t.Markdown(), "| a | b |\n|---|---|\n");
  EXPECT_EQ(t.Csv(), "a,b\n");
}

TEST(JsonNumber, FiniteInfiniteAndNaN) {
  EXPECT_EQ(JsonNumber(1.25).dump(), "1.25");
  EXPECT_EQ(JsonNumber(0.1).dump(), "0.1");  // shortest round-trip form
  EXPECT_EQ(JsonNumber(kInf).dump(), "\"inf\"");
  EXPECT_EQ(JsonNumber(-kInf).dump(), "\"-inf\"");
  EXPECT_EQ(JsonNumber(kNaN).dump(), "null");
}

TEST(JsonNumber, FromJsonNumberInvertsIt) {
  for (double v : {0.0, -3.5, 1.0 / 3.0, 1e300, kInf, -kInf}) {
    const std::optional<double> back = FromJsonNumber(nlohmann::json::parse(JsonNumber(v).dump()));
    ASSERT_TRUE(back.has_value()) << v;
    EXPECT_EQ(*back, v);
  }
  const std::optional<double> nan = FromJsonNumber(JsonNumber(kNaN));
  ASSERT_TRUE(nan.has_value());
  EXPECT_TRUE(std::isnan(*nan));
  EXPECT_FALSE(FromJsonNumber(nlohmann::json("nan")).has_value());
  EXPECT_FALSE(FromJsonNumber(nlohmann::json("Infinity")).has_value());
  EXPECT_FALSE(FromJsonNumber(nlohmann::json(true)).has_value());
  EXPECT_FALSE(FromJsonNumber(nlohmann::json::object()).has_value());
}

// Num replaced local helpers that printed through a std::ostream at a precision:
// the bytes must be the stream's.
TEST(NumberText, NumIsWhatAStreamPrintsAtThatPrecision) {
  for (int digits : {4, 5, 6, 17}) {
    for (double v : {0.0, 1.0, -2.5, 1.0 / 3.0, 53.4567891, 1.5e6, 2.5e-7, 123456.0, kInf, -kInf}) {
      std::ostringstream s;
      s.precision(digits);
      s << v;
      EXPECT_EQ(Num(v, digits), s.str()) << v << " at " << digits;
    }
  }
  EXPECT_EQ(Num(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(Num(1.5e6, 4), "1.5e+06");
  EXPECT_EQ(Num(0.1, 17), "0.10000000000000001");
}

TEST(NumberText, FixedHasThatManyDecimals) {
  EXPECT_EQ(Fixed(12.3, 2), "12.30");
  EXPECT_EQ(Fixed(0.125, 2), "0.12");  // printf: an exact binary half rounds to even
  EXPECT_EQ(Fixed(-0.04, 1), "-0.0");
  EXPECT_EQ(Fixed(kInf, 3), "inf");
  EXPECT_EQ(Fixed(1e20, 0), "100000000000000000000");
}

}  // namespace
}  // namespace smc::report
