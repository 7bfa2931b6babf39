#include "pipeline/diff/report_diff.h"

#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/diff/diff_command.h"
#include "tests/diff/tree_fixture.h"

namespace smc::diff {
namespace {

using Type = Change::Type;

TEST_F(Trees, IdenticalTreesAreEqual) {
  Both("t/result.json", Result("steady_state", "-0.9767773015321464"));
  Both("t/table.csv", "quantity,value,flag\nw_ss,-0.9768,ok\n");
  Both("index.md", "# index\n| t | 31 cells |\n");
  const TreeDiff d = DiffTrees(Old(), New());
  EXPECT_TRUE(d.Equal()) << FormatDiff(d);
  EXPECT_EQ(d.files_compared, 3);
  EXPECT_GT(d.cells_compared, 5);
  EXPECT_TRUE(Has(FormatDiff(d), "equal: 3 files"));
}

TEST_F(Trees, ProvenanceIsIgnoredInJsonAndMaskedInText) {
  Write("old", "t/result.json", Result("steady_state", "1.5", "ok", "b96f9d2bddf6", "vm"));
  Write("new", "t/result.json", Result("steady_state", "1.5", "ok", "0123456789ab", "ci-runner"));
  Write("old", "t/table.md", "Revision b96f9d2bddf6, 2026-12-13T03:34:20Z, host vm; 1.5 ft\n");
  Write("new", "t/table.md", "Revision 0123456789ab, 2026-12-13T03:34:20Z, host ci-runner; 1.5 ft\n");
  const TreeDiff d = DiffTrees(Old(), New());
  EXPECT_TRUE(d.Equal()) << FormatDiff(d);
}

// A committed study cited at the very commit the old report was made at, and cited the same in
// a report made at a later revision, is no change; a study cited at another commit still is.
TEST_F(Trees, ACitedCommitEqualToOneSidesRevisionIsMaskedOnBothSides) {
  Write("old", "t/result.json", Result("comparison_summary", "1.5", "ok", "c3d7b7c4108f", "vm"));
  Write("new", "t/result.json", Result("comparison_summary", "1.5", "ok", "12de51d0a1b2", "vm"));
  Write("old", "t/table.md", "Revision c3d7b7c4108f, host vm.\n\nper_case (commit c3d7b7c4108f): 11 of 24\n");
  Write("new", "t/table.md", "Revision 12de51d0a1b2, host vm.\n\nper_case (commit c3d7b7c4108f): 11 of 24\n");
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal()) << FormatDiff(DiffTrees(Old(), New()));
  Write("new", "t/table.md", "Revision 12de51d0a1b2, host vm.\n\nper_case (commit e7fec23de4d5): 11 of 24\n");
  const TreeDiff d = DiffTrees(Old(), New());
  EXPECT_FALSE(d.Equal());
  EXPECT_TRUE(Has(FormatDiff(d), "e7fec23de4d5")) << FormatDiff(d);
}

TEST_F(Trees, ANumberIsHeldToTheClassOfItsReportKind) {
  // 1e-5 relative: inside optimiser_path (1e-3), outside converged_solver (1e-7).
  Write("old", "opt/result.json", Result("optimisation", "1.098"));
  Write("new", "opt/result.json", Result("optimisation", "1.09801"));
  Write("old", "ss/result.json", Result("steady_state", "1.098"));
  Write("new", "ss/result.json", Result("steady_state", "1.09801"));
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].file, "ss/result.json");
  EXPECT_EQ(d.changes[0].where, "/rows/0/value");
  EXPECT_EQ(d.changes[0].type, Type::kNumber);
  const std::string text = FormatDiff(d);
  EXPECT_TRUE(Has(text, "ss/result.json /rows/0/value: 1.098 -> 1.09801 (outside converged_solver")) << text;
  EXPECT_TRUE(Has(text, "CHANGED: 2 files")) << text;
}

TEST_F(Trees, TheResolvedScenarioIsAnInputHeldToTheStrictestClass) {
  Write("old", "t/result.json", "{\"scenario\": {\"kind\": \"optimisation\", \"z_cmd_ft\": 55.0}, \"rms\": 1.0}");
  Write("new", "t/result.json", "{\"scenario\": {\"kind\": \"optimisation\", \"z_cmd_ft\": 55.0001}, \"rms\": 1.0001}");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].where, "/scenario/z_cmd_ft");
  EXPECT_TRUE(Has(FormatDiff(d), "outside closed_form")) << FormatDiff(d);
}

TEST_F(Trees, TextMustBeEqualExactly) {
  Write("old", "t/result.json", Result("optimisation", "1.0", "ok"));
  Write("new", "t/result.json", Result("optimisation", "1.0", "EXCEEDS"));
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].type, Type::kText);
  EXPECT_TRUE(Has(FormatDiff(d), "/rows/0/flag: \"ok\" -> \"EXCEEDS\"")) << FormatDiff(d);
}

TEST_F(Trees, AJsonLeafOnOneSideOnlyIsAChange) {
  Both("t/result.json", Result("optimisation", "1.0"));
  Write("old", "u/result.json", "{\"scenario\": {\"kind\": \"optimisation\"}, \"a\": 1}");
  Write("new", "u/result.json", "{\"scenario\": {\"kind\": \"optimisation\"}, \"b\": 1}");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 2u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].type, Type::kRemoved);
  EXPECT_EQ(d.changes[1].type, Type::kAdded);
}

TEST_F(Trees, CsvCellsAreComparedPerColumnWithTheirPrintedDigit) {
  Both("t/result.json", Result("steady_state", "1.0"));
  Write("old", "t/table.csv", "quantity,Published,Reproduced,flag\nw_ss,-0.9606,-0.9768,ok\nq_ss,0,0.1234,ok\n");
  // -0.9769: one unit of the printed digit (a rounding of values within tolerance);
  // 0.1240: six units, a change.
  Write("new", "t/table.csv", "quantity,Published,Reproduced,flag\nw_ss,-0.9606,-0.9769,ok\nq_ss,0,0.1240,ok\n");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_TRUE(Has(FormatDiff(d), "t/table.csv line 3, column Reproduced (in: q_ss,0,0.1240,ok): 0.1234 -> 0.1240"))
      << FormatDiff(d);
}

TEST_F(Trees, ACountInProseIsNotRoundedAway) {
  Both("t/result.json", Result("optimisation", "1.0"));
  Write("old", "t/table.md", "3 of 4 observations agree\n");
  Write("new", "t/table.md", "4 of 4 observations agree\n");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_TRUE(Has(FormatDiff(d), "line 1, number 1")) << FormatDiff(d);
}

TEST_F(Trees, AnInsertedRowIsOneAddedRow) {
  Both("t/result.json", Result("optimisation", "1.0"));
  Write("old", "t/table.md", "| a | 1.0 |\n| b | 2.0 |\n| c | 3.0 |\n");
  Write("new", "t/table.md", "| a | 1.0 |\n| b | 2.0 |\n| planes at limit | 97 % |\n| c | 3.0 |\n");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].type, Type::kAdded);
  EXPECT_TRUE(Has(FormatDiff(d), "t/table.md line 3: added: | planes at limit | 97 % |")) << FormatDiff(d);
}

TEST_F(Trees, AChangedTextRowShowsBothVersions) {
  Both("t/result.json", Result("optimisation", "1.0"));
  Write("old", "t/table.md", "first\nverdict: agrees\nlast\n");
  Write("new", "t/table.md", "first\nverdict: disagrees\nlast\n");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_EQ(d.changes[0].type, Type::kText);
  EXPECT_TRUE(Has(FormatDiff(d), "t/table.md line 2: verdict: agrees -> verdict: disagrees")) << FormatDiff(d);
}

TEST_F(Trees, AChangeInsideALongLineIsShownWhereItIs) {
  Both("t/result.json", Result("optimisation", "1.0"));
  const std::string head(200, 'a'), tail(200, 'z');
  Write("old", "t/table.md", head + " an outside file, section 9 " + tail + "\n");
  Write("new", "t/table.md", head + " docs/rebuilt.md " + tail + "\n");
  const std::string text = FormatDiff(DiffTrees(Old(), New()));
  EXPECT_TRUE(Has(text, "a an outside file, section 9 z")) << text;
  EXPECT_TRUE(Has(text, "a docs/rebuilt.md z")) << text;
  EXPECT_LT(text.size(), 400u) << text;
}

TEST_F(Trees, AFileOnOneSideOnlyIsAChange) {
  Both("t/result.json", Result("simulation", "1.0"));
  Write("new", "t/diagram.svg", "<svg/>\n");
  Write("old", "t/old.csv", "a\n1\n");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 2u) << FormatDiff(d);
  const std::string text = FormatDiff(d);
  EXPECT_TRUE(Has(text, "added file: t/diagram.svg")) << text;
  EXPECT_TRUE(Has(text, "removed file: t/old.csv")) << text;
  EXPECT_TRUE(Has(text, "0 changed cells, 1 added files, 1 removed files")) << text;
}

TEST_F(Trees, TheCommittedStudiesFolderIsSkippedOnBothSides) {
  // reports/studies/ holds committed studies that `reproduce` never regenerates (make check).
  Both("t/result.json", Result("simulation", "1.0"));
  Write("old", "studies/replicates_r64/table15/result.json", Result("optimisation", "0.5"));
  Write("old", "studies/replicates_r64/README.md", "R = 64\n");
  TreeDiff d = DiffTrees(Old(), New());
  EXPECT_TRUE(d.Equal()) << FormatDiff(d);
  EXPECT_EQ(d.files_compared, 1);
  Write("new", "studies/other/table.md", "x\n");
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal());
  // Only the top-level folder: a report's own `studies` subfolder, or a file so named, is compared.
  Write("old", "t/studies/table.md", "a 1\n");
  d = DiffTrees(Old(), New());
  ASSERT_EQ(d.changes.size(), 1u) << FormatDiff(d);
  EXPECT_TRUE(Has(FormatDiff(d), "removed file: t/studies/table.md")) << FormatDiff(d);
}

TEST_F(Trees, ReportMarkersAreLeftOut) {
  // .smc-report lists the folder's files, which are compared one by one: a marker written
  // before the list (one line) against one with it, or on one side only, is no change.
  Both("t/result.json", Result("simulation", "1.0"));
  Write("old", "t/.smc-report", "smc_repro report folder: the next run writing here replaces it as a whole.\n");
  Write("new", "t/.smc-report", "smc_repro report folder: ...\nresult.json\n");
  Write("new", "u/.smc-report", "x\n");
  const TreeDiff d = DiffTrees(Old(), New());
  EXPECT_TRUE(d.Equal()) << FormatDiff(d);
  EXPECT_EQ(d.files_compared, 1);
  Write("new", "t/.smc-report.md", "a file so named otherwise\n");
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
}

// A PNG of `w` x `h` pixels (signature and IHDR) followed by `pixels` (not a decodable image:
// the diff reads only the header).
std::string Png(int w, int h, const std::string& pixels) {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  s += std::string("\0\0\0\x0dIHDR", 8);
  for (int v : {w, h}) s += {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  s += std::string("\x08\x06\0\0\0", 5);
  return s + pixels;
}

TEST_F(Trees, ImagesAreComparedByTheirHeaderNotTheirPixels) {
  Write("old", "t/figure28.png", Png(640, 480, "old pixels"));
  Write("new", "t/figure28.png", Png(640, 480, "new pixels"));
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal());
  Write("new", "t/figure28.png", Png(640, 481, "new pixels"));  // another size
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
  Write("new", "t/figure28.png", std::string(Png(640, 480, "").size() + 10, '\0'));  // zero-filled
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
  Write("new", "t/figure28.png", Png(640, 480, "new pixels"));
  Write("old", "t/figure29.png", "x");
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
}

// A NUL byte in a text file is a change (and equal only when identical),
// any other file is compared byte for byte, and the execution facts are timing.
TEST_F(Trees, ANulByteInATextFileIsAChangeNotBinary) {
  Write("old", "t/table.csv", "quantity,value\nw_ss,1.000\n");
  Write("new", "t/table.csv", std::string("quantity,value\nw_ss,2.000\n") + '\0');
  TreeDiff d = DiffTrees(Old(), New());
  ASSERT_FALSE(d.Equal());
  EXPECT_TRUE(Has(FormatDiff(d), "a NUL byte in a text file (new side)")) << FormatDiff(d);
  Write("old", "t/table.csv", std::string(20, '\0'));
  Write("new", "t/table.csv", std::string(20, '\0'));
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal());  // byte-identical
  Write("new", "t/table.md", "# x\n");
  Write("old", "t/table.md", std::string(4, '\0'));  // zero-filled by a crash
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
}

TEST_F(Trees, FilesTheDiffDoesNotReadAsTextAreComparedByteForByte) {
  Write("old", "t/notes.bin", "abc");
  Write("new", "t/notes.bin", "abc");
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal());
  Write("new", "t/notes.bin", "abd");
  const TreeDiff d = DiffTrees(Old(), New());
  ASSERT_FALSE(d.Equal());
  EXPECT_TRUE(Has(FormatDiff(d), "compared byte for byte")) << FormatDiff(d);
}

TEST_F(Trees, TheExecutionFactsAreTimingLikeTheProvenance) {
  Write("old", "t/result.json",
        "{\"scenario\": {\"kind\": \"ensemble\"}, \"execution\": {\"members_computed_here\": 5, \"workers\": 1}, \"x\": 1}");
  Write("new", "t/result.json",
        "{\"scenario\": {\"kind\": \"ensemble\"}, \"execution\": {\"members_computed_here\": 0, \"workers\": 5}, \"x\": 1}");
  EXPECT_TRUE(DiffTrees(Old(), New()).Equal());
}

TEST_F(Trees, ADeepOrOutOfRangeResultJsonIsBadInputNamingTheLine) {
  Write("old", "t/result.json", std::string(50000, '[') + std::string(50000, ']'));
  Write("new", "t/result.json", "[]");
  EXPECT_THROW(DiffTrees(Old(), New()), InputError);
  Write("old", "t/result.json", "{\n\"x\": 1e999999}");
  try {
    DiffTrees(Old(), New());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(Has(e.what(), "within the range of a double")) << e.what();
  }
  // 200 levels (within the bound) are compared, without recursion.
  Write("old", "t/result.json", std::string(200, '[') + "1" + std::string(200, ']'));
  Write("new", "t/result.json", std::string(200, '[') + "2" + std::string(200, ']'));
  EXPECT_FALSE(DiffTrees(Old(), New()).Equal());
}

TEST_F(Trees, AMissingTreeIsBadInput) {
  Both("t/result.json", Result("simulation", "1.0"));
  EXPECT_THROW(DiffTrees(Old(), Old() + "-missing"), InputError);
}

TEST_F(Trees, BrokenJsonIsBadInputNamingTheFileAndLine) {
  Write("old", "t/result.json", "{\n  \"a\": 1,\n  \"b\": \n}\n");
  Write("new", "t/result.json", "{\"a\": 1}");
  try {
    DiffTrees(Old(), New());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.file(), "old/t/result.json")) << e.file();
    EXPECT_EQ(e.line(), 4);
  }
}

TEST_F(Trees, TheCommandExitsZeroWhenEqualOneOnAChange) {
  Both("t/result.json", Result("steady_state", "1.0"));
  std::ostringstream out;
  EXPECT_EQ(RunDiff({Old(), New()}, false, out), 0);
  Write("new", "t/result.json", Result("steady_state", "2.0"));
  EXPECT_EQ(RunDiff({Old(), New()}, false, out), 1);
  EXPECT_TRUE(Has(out.str(), "1.0 -> 2.0")) << out.str();
  EXPECT_THROW(RunDiff({Old()}, false, out), InputError);
  EXPECT_THROW(RunDiff({Old(), New(), New()}, true, out), InputError);
}

}  // namespace
}  // namespace smc::diff
