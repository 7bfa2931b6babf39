// Strict YAML all the way (strict_yaml.h, yaml_limits.h): duplicate keys, numbers that are
// not plain decimals, out-of-range values, deep nesting, alias bombs, folders as files,
// and the scenario-name rule.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/common/yaml_limits.h"
#include "tests/support/scratch_dir.h"

namespace smc {
namespace {
namespace fs = std::filesystem;

// The InputError message for `text` (a mapping) read by `read`; "" when none.
std::string ErrorOf(const std::string& text, const std::function<void(YamlMap&)>& read = {}) {
  try {
    YAML::Node doc = ParseYamlText(text, "t.yaml");
    if (read) {
      YamlMap m(doc, "t.yaml", "");
      read(m);
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string NumberError(const std::string& value) {
  return ErrorOf("x: " + value + "\n", [](YamlMap& m) { m.Number("x"); });
}

TEST(StrictYaml, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(ErrorOf("a: 1\nb: 2\na: 3\n"),
            "t.yaml:3: key 'a': each key once in a mapping ('a' is also on line 1)");
  EXPECT_EQ(ErrorOf("s:\n  k: 1\n  j: 2\n  k: 1\n"),
            "t.yaml:4: key 's.k': each key once in a mapping ('k' is also on line 2)");
  EXPECT_EQ(ErrorOf("l:\n  - {p: 1, p: 2}\n"),
            "t.yaml:2: key 'l[0].p': each key once in a mapping ('p' is also on line 2)");
}

TEST(StrictYaml, PlainDecimalNumbersAreAccepted) {
  for (const char* v : {"1", "-2.5", ".5", "+3", "5.", "1e-3", "6.02E23", "-0", "1.7e308"}) {
    SCOPED_TRACE(v);
    EXPECT_EQ(NumberError(v), "");
  }
  double x = 0;
  ParseYamlText("x: 1e-3", "t");
  EXPECT_EQ(ParseDecimal("1e-3", &x), "");
  EXPECT_EQ(x, 1e-3);
}

TEST(StrictYaml, QuotedTaggedHexAndOutOfRangeNumbersAreRefusedWithWhatWasFound) {
  EXPECT_EQ(NumberError("\"0.001\""), "t.yaml:1: key 'x': a plain decimal number, got the quoted text '0.001'");
  EXPECT_EQ(NumberError("'2'"), "t.yaml:1: key 'x': a plain decimal number, got the quoted text '2'");
  EXPECT_NE(NumberError("!!str 2").find("tagged"), std::string::npos);
  EXPECT_EQ(NumberError("0x1p3"), "t.yaml:1: key 'x': a decimal number, got the hexadecimal '0x1p3'");
  EXPECT_EQ(NumberError("0x10"), "t.yaml:1: key 'x': a decimal number, got the hexadecimal '0x10'");
  EXPECT_NE(NumberError("1e309").find("out of range"), std::string::npos) << NumberError("1e309");
  EXPECT_NE(NumberError("-1e400").find("out of range"), std::string::npos);
  EXPECT_EQ(NumberError(".inf"), "t.yaml:1: key 'x': a finite number, got '.inf'");
  EXPECT_EQ(NumberError(".nan"), "t.yaml:1: key 'x': a finite number, got '.nan'");
  for (const char* v : {"inf", "nan", "infinity", "1_000", "1,5", "1e", "--1", " ", "0b1"})
    EXPECT_NE(NumberError(v), "") << v;
}

TEST(StrictYaml, NestingPastTheBoundIsRefusedWithThatReason) {
  const auto nest = [](int n) { return "x: " + std::string(n, '[') + std::string(n, ']') + "\n"; };
  EXPECT_EQ(ErrorOf(nest(30)), "");
  EXPECT_NE(ErrorOf(nest(40)).find("nesting at most 32 levels deep"), std::string::npos) << ErrorOf(nest(40));
  // Far past it: the parser's own guard; still a message, not a crash.
  EXPECT_NE(ErrorOf(nest(100000)).find("nesting at most 32 levels deep"), std::string::npos);
}

TEST(StrictYaml, AliasBombIsRefused) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    text += "]\n";
  }
  EXPECT_NE(ErrorOf(text).find("aliases counted as expanded"), std::string::npos) << ErrorOf(text);
}

TEST(StrictYaml, FolderMissingAndNonRegularFiles) {
  const fs::path d = test_support::TempPath("yaml");
  fs::create_directories(d);
  try {
    LoadYamlFile(d.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a file, got a folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadYamlFile((d / "absent.yaml").string()), InputError);
  EXPECT_THROW(LoadYamlFile("/dev/null"), InputError);
  fs::remove_all(d);
}

TEST(StrictYaml, PathComponentRule) {
  const auto name_error = [](const std::string& v) {
    return ErrorOf("name: " + v + "\n", [](YamlMap& m) { m.PathComponent("name"); });
  };
  for (const std::string& ok : std::vector<std::string>{"table13", "figure-35", "a.b_c", std::string(64, 'z')})
    EXPECT_EQ(name_error(ok), "") << ok;
  for (const std::string& bad : std::vector<std::string>{"\"..\"", "\".\"", "../x", "/abs", "a/b", "\"a b\"", ".hidden",
                                std::string(65, 'z'), "\"tab\\there\"", "\"\""})
    EXPECT_NE(name_error(bad).find("t.yaml:1: key 'name'"), std::string::npos) << bad;
}

// A second document is an error (it was ignored); the input on which yaml-cpp's LoadAll never
// ends (found by the fuzzer) ends in an error at once.
TEST(StrictYaml, ASecondDocumentIsRefusedWhereItStarts) {
  EXPECT_NE(ErrorOf("a: 1\n---\nb: 2\n").find("key '<root>': one YAML document"), std::string::npos)
      << ErrorOf("a: 1\n---\nb: 2\n");
  EXPECT_EQ(ErrorOf("---\na: 1\n...\n"), "");  // one document with its markers
  EXPECT_NE(ErrorOf(",nnameame: ble13\nki: t"), "");
}

TEST(StrictYaml, WholeNumbersOverTheFullUnsignedRangeOrTheirStatedBound) {
  const auto seed = [](const std::string& v) {
    std::uint64_t got = 0;
    const std::string e = ErrorOf("seed: " + v + "\n", [&](YamlMap& m) { got = m.Unsigned("seed"); });
    return e.empty() ? std::to_string(got) : e;
  };
  EXPECT_EQ(seed("18446744073709551615"), "18446744073709551615");
  EXPECT_EQ(seed("9007199254740993"), "9007199254740993");  // 2^53 + 1, exact
  for (const std::string bad : {"18446744073709551616", "-1", "1.5", "1e3", "\"7\"", "0x10"})
    EXPECT_NE(seed(bad).find("a whole number from 0 to 18446744073709551615"), std::string::npos) << bad;
  EXPECT_NE(ErrorOf("n: 2000000000\n", [](YamlMap& m) { m.Integer("n"); }).find("from -1000000000 to 1000000000"),
            std::string::npos);
}

}  // namespace
}  // namespace smc
