// Failure output is clean and deterministic: one-line table cells without addresses, and
// numbers that stay short however large they are.
#include <gtest/gtest.h>

#include "pipeline/common/one_line.h"
#include "pipeline/compare/cells.h"
#include "pipeline/report/markdown.h"
#include "pipeline/common/number_text.h"

namespace smc {
namespace {

TEST(FailureOutput, MessagesBecomeOneLineWithoutAddresses) {
  EXPECT_EQ(OneLine("Ceres: line one\n  line two\r\n\tat 0x7ffd5e8a1c20 done\n"),
            "Ceres: line one line two at 0x... done");
  EXPECT_EQ(OneLine("short 0x1f stays"), "short 0x1f stays");
  EXPECT_EQ(OneLine(std::string(50, 'a'), 10), "aaaaaaa...");
}

TEST(FailureOutput, MarkdownCellsAreOneLine) {
  report::Table t({"what", "status"});
  t.Row({"solve", "failed:\nstep 1\nobject at 0xdeadbeef12"});
  const std::string md = t.Markdown();
  EXPECT_NE(md.find("| solve | failed: step 1 object at 0x... |"), std::string::npos) << md;
}

TEST(FailureOutput, HugeNumbersArePrintedShort) {
  EXPECT_EQ(compare::FormatNumber(1e300, 3), "1e+300");
  EXPECT_EQ(compare::FormatNumber(-2.5e20, 2), "-2.5e+20");
  EXPECT_EQ(compare::FormatNumber(12.3456, 2), "12.35");
  EXPECT_EQ(compare::FormatPercent(1e200), "1e+200");
  EXPECT_EQ(compare::FormatPercent(3.14159), "3.14");
  EXPECT_EQ(Num(1.0 / 3.0, 6), "0.333333");  // resource-bound messages
}

}  // namespace
}  // namespace smc
