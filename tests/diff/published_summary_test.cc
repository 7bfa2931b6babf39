#include "pipeline/diff/published_summary.h"

#include <gtest/gtest.h>

#include "tests/diff/tree_fixture.h"

namespace smc::diff {
namespace {

TEST_F(Trees, PublishedSummaryListsTheFlaggedRowsOfEachTable) {
  Write("new", "table14/result.json", Result("steady_state", "1.0"));
  Write("new", "table14/table.csv", "eta,quantity,Published,Reproduced,flag\n0.0,z_ss,-5.0,-5.2,EXCEEDS\n0.5,w_ss,1,1,ok\n");
  Write("new", "table18/result.json", Result("comparison_summary", "1.0"));
  Write("new", "table18/table.md",
        "# t\n\n| claim | case | verdict |\n|---|---|---|\n| a | ss3 | agrees |\n| b | ss4 | DIFFERS (sign) |\n| c | ss4 | self-check, not counted |\n");
  const auto tables = SummarisePublished(New());
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].name, "table14");
  EXPECT_EQ(tables[0].cells_outside, 1);
  ASSERT_EQ(tables[0].flagged_rows.size(), 1u);
  EXPECT_EQ(tables[0].flagged_rows[0],
            "table.csv line 2: eta=0.0, quantity=z_ss, Published=-5.0, Reproduced=-5.2, flag=EXCEEDS");
  ASSERT_EQ(tables[1].flagged_rows.size(), 1u);
  EXPECT_EQ(tables[1].flagged_rows[0], "table.md line 6: claim=b, case=ss4, verdict=DIFFERS (sign)");
  const std::string text = FormatPublished(tables, {});
  EXPECT_TRUE(Has(text, "table14: 1 of 3 published cells outside tolerance\n")) << text;
  EXPECT_TRUE(Has(text, "total: 2 of 6")) << text;
}

TEST_F(Trees, PublishedSummaryOfTwoTreesShowsTheOldCounts) {
  Write("old", "table14/result.json", Result("steady_state", "1.0"));
  Write("old", "gone/result.json", Result("steady_state", "1.0"));
  Write("new", "table14/result.json", Result("steady_state", "1.0"));
  Write("new", "fresh/result.json", Result("steady_state", "1.0"));
  const std::string text = FormatPublished(SummarisePublished(New()), SummarisePublished(Old()));
  EXPECT_TRUE(Has(text, "table14: 1 of 3 published cells outside tolerance (was 1 of 3)")) << text;
  EXPECT_TRUE(Has(text, "fresh: 1 of 3 published cells outside tolerance (new report)")) << text;
  EXPECT_TRUE(Has(text, "gone: removed report (was 1 of 3)")) << text;
}

}  // namespace
}  // namespace smc::diff
