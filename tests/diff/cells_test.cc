#include "pipeline/diff/cells.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/common/input_error.h"

namespace smc::diff {
namespace {

TEST(Cells, NumbersKnowTheirPrintedUnit) {
  NumberCell c;
  ASSERT_TRUE(ParseNumber("-0.9768", &c));
  EXPECT_DOUBLE_EQ(c.value, -0.9768);
  EXPECT_DOUBLE_EQ(c.printed_unit, 1e-4);
  ASSERT_TRUE(ParseNumber("12", &c));
  EXPECT_DOUBLE_EQ(c.printed_unit, 0.0);
  ASSERT_TRUE(ParseNumber("1e-3", &c));
  EXPECT_DOUBLE_EQ(c.value, 1e-3);
  EXPECT_DOUBLE_EQ(c.printed_unit, 0.0);
  ASSERT_TRUE(ParseNumber("-inf", &c));
  EXPECT_TRUE(std::isinf(c.value) && c.value < 0);
  EXPECT_FALSE(ParseNumber(".inf", &c));  // the reference's YAML spelling stays text
  EXPECT_FALSE(ParseNumber("3rd", &c));
  EXPECT_FALSE(ParseNumber("1.5 ft", &c));
  EXPECT_FALSE(ParseNumber("", &c));
}

TEST(Cells, TextLinesSplitIntoTextAndNumbers) {
  const auto rows = TextRows("table13: 31 cells, 1.5 % (Eq. 186-187), rev b96f9d2\nsecond line 2");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].skeleton, "table13: # cells, # % (Eq. #-#), rev b96f9d2");
  ASSERT_EQ(rows[0].numbers.size(), 4u);
  EXPECT_EQ(rows[0].numbers[0].text, "31");
  EXPECT_EQ(rows[0].numbers[1].text, "1.5");
  EXPECT_EQ(rows[0].numbers[3].text, "187");
  EXPECT_EQ(rows[1].line, 2);
  EXPECT_EQ(rows[1].skeleton, "second line #");
}

TEST(Cells, EigenvaluesAsPrintedSplitIntoTheirParts) {
  const auto rows = TextRows("-0.12+0.5i, -3");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].skeleton, "#+#i, #");
  ASSERT_EQ(rows[0].numbers.size(), 3u);
  EXPECT_EQ(rows[0].numbers[0].text, "-0.12");
  EXPECT_EQ(rows[0].numbers[1].text, "0.5");
}

TEST(Cells, CsvFieldsAreNumbersOrQuotedText) {
  const auto rows = CsvRows("t.csv", "name,\"Q, diag\",value\nsimo,\"diag(100, 1)\",1.87\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].skeleton, "\"simo\",\"diag(100, 1)\",#");
  ASSERT_EQ(rows[1].numbers.size(), 1u);
  EXPECT_EQ(rows[1].numbers[0].column, "value");
  EXPECT_EQ(rows[1].line, 2);
}

TEST(Cells, UnterminatedQuoteIsBadInputWithItsLine) {
  try {
    CsvRows("t.csv", "a,b\n1,\"open\n2,3\n");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.csv");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("closing quote"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smc::diff
