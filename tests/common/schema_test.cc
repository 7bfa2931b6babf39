// The schema archives (schema.h, schema_yaml.h, schema_json.h) on a small struct of every kind
// of field: the first broken rule as a sentence, NaN failing every rule, the key without the
// kNotInKey fields, strict reading with file, key, line and expectation, defaults written back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/common/schema.h"
#include "pipeline/common/schema_json.h"
#include "pipeline/common/schema_yaml.h"

namespace smc {
namespace {

enum class Colour { kRed, kBlue };

struct Inner {
  double gain = 2.0;
  static constexpr const char* kSchemaName = "Inner";
  template <class A>
  void Serialize(A* a) {
    a->Visit("gain", &gain, schema::Check([&] { return gain > 0.0; }, "a positive gain"));
  }
};

struct Sample {
  double t_end_s = 10.0;
  double dt_s = 1.0;
  int points = 3;
  std::uint64_t seed = 7;
  bool fast = false;
  std::optional<double> speed;
  Colour colour = Colour::kRed;
  std::vector<Colour> palette = {Colour::kRed};
  Inner inner;
  int threads = 2;
  int derived = 5;
  static constexpr const char* kSchemaName = "Sample";
  template <class A>
  void Serialize(A* a) {
    using schema::Check;
    a->Visit("t_end_s", &t_end_s, Check([&] { return t_end_s > 0.0; }, "a positive run length in s"));
    a->Visit("dt_s", &dt_s, Check([&] { return dt_s > 0.0 && dt_s <= t_end_s; }, "a positive step, at most t_end_s"));
    a->Group("grid", [&](auto* g) { g->Visit("points", &points, Check([&] { return points >= 2; }, "an integer >= 2")); });
    a->Visit("seed", &seed);
    a->Visit("fast", &fast);
    a->Visit("speed", &speed);
    a->Choice("colour", &colour, {{Colour::kRed, "red"}, {Colour::kBlue, "blue"}});
    a->ChoiceList("palette", &palette, {{Colour::kRed, "red"}, {Colour::kBlue, "blue"}},
                  Check([&] { return !palette.empty(); }, "a list of red and/or blue"));
    a->Visit("inner", &inner);
    a->Visit("threads", &threads, schema::kNotInKey);
    a->Visit("derived", &derived, schema::kDerived);
  }
};

TEST(Schema, ValidateGivesTheFirstBrokenRuleAndNaNFailsEveryRule) {
  Sample s;
  EXPECT_EQ(schema::Validate(s), "");
  s.dt_s = 20.0;
  EXPECT_EQ(schema::Validate(s), "Sample.dt_s = 20: expected a positive step, at most t_end_s.");
  s.t_end_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(schema::Validate(s), "Sample.t_end_s = nan: expected a positive run length in s.");
  s = Sample{};
  s.inner.gain = -1.0;  // a nested struct's sentence names the nested struct
  EXPECT_EQ(schema::Validate(s), "Inner.gain = -1: expected a positive gain.");
  s = Sample{};
  s.points = 1;  // a group's fields are the struct's own
  EXPECT_EQ(schema::Validate(s), "Sample.points = 1: expected an integer >= 2.");
}

TEST(Schema, TheKeyHoldsEveryFieldButTheNotInKeyOnes) {
  const Sample s;
  EXPECT_EQ(schema::Key(s),
            "{t_end_s 10 dt_s 1 points 3 seed 7 fast false speed none colour red palette [red] inner {gain 2} "
            "derived 5}");
  Sample t;
  t.threads = 8;
  EXPECT_EQ(schema::Key(t), schema::Key(s));
  t.dt_s = 0.1;  // 17 digits: 0.10000000000000001
  EXPECT_NE(schema::Key(t).find("dt_s 0.10000000000000001"), std::string::npos) << schema::Key(t);
}

TEST(Schema, JsonHoldsEveryField) {
  Sample s;
  s.t_end_s = std::numeric_limits<double>::infinity();
  const nlohmann::json j = schema::ToJson(s);
  EXPECT_EQ(j["t_end_s"], "inf");
  EXPECT_EQ(j["colour"], "red");
  EXPECT_EQ(j["palette"], nlohmann::json::array({"red"}));
  EXPECT_EQ(j["inner"]["gain"], 2.0);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_TRUE(j["speed"].is_null());
}

// The InputError of reading `text` into a Sample ("" when none), and the document after reading.
std::string ReadError(const std::string& text, Sample* out = nullptr, YAML::Node* doc_out = nullptr,
                      const schema::ReadOptions& how = {.required = {"t_end_s"}}) {
  YAML::Node doc = YAML::Load(text);
  try {
    YamlMap m(doc, "s.yaml", "sec");
    Sample s;
    schema::Read(m, &s, how);
    m.Finish();
    if (out) *out = s;
  } catch (const InputError& e) {
    return e.what();
  }
  if (doc_out) *doc_out = doc;
  return "";
}

TEST(Schema, ReadingIsStrictAndNamesFileKeyLineAndExpectation) {
  Sample s;
  YAML::Node doc;
  ASSERT_EQ(ReadError("t_end_s: 20\ncolour: blue\npalette: [blue, red]\ngrid: {points: 4}\nseed: 9\n", &s, &doc), "");
  EXPECT_EQ(s.t_end_s, 20.0);
  EXPECT_EQ(s.colour, Colour::kBlue);
  EXPECT_EQ(s.palette, (std::vector<Colour>{Colour::kBlue, Colour::kRed}));
  EXPECT_EQ(s.points, 4);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.derived, 5);  // not a key
  // Defaults written back (what `resolved` shows), derived fields not.
  EXPECT_EQ(doc["dt_s"].as<double>(), 1.0);
  EXPECT_EQ(doc["inner"]["gain"].as<double>(), 2.0);
  EXPECT_EQ(doc["fast"].as<bool>(), false);
  EXPECT_FALSE(doc["derived"]);

  EXPECT_EQ(ReadError("dt_s: 1\n"), "s.yaml:1: key 'sec.t_end_s': this key is missing");
  EXPECT_EQ(ReadError("t_end_s: 10\ndt_s: 20\n"),
            "s.yaml:2: key 'sec.dt_s': a positive step, at most t_end_s");
  EXPECT_EQ(ReadError("t_end_s: 10\ngrid:\n  points: 1\n"), "s.yaml:3: key 'sec.grid.points': an integer >= 2");
  EXPECT_EQ(ReadError("t_end_s: 10\ncolour: green\n"), "s.yaml:2: key 'sec.colour': one of [red, blue], got 'green'");
  EXPECT_EQ(ReadError("t_end_s: 10\npalette: [red, green]\n"),
            "s.yaml:2: key 'sec.palette': a list of red and/or blue, got 'green'");
  EXPECT_EQ(ReadError("t_end_s: 10\ninner: {gain: 0}\n"), "s.yaml:2: key 'sec.inner.gain': a positive gain");
  EXPECT_EQ(ReadError("t_end_s: 10\ninner: {gain: 1, loss: 2}\n"),
            "s.yaml:2: key 'sec.inner.loss': unknown key (known here: gain)");
  EXPECT_EQ(ReadError("t_end_s: 10\nseed: -1\n"),
            "s.yaml:2: key 'sec.seed': a whole number from 0 to 18446744073709551615 (2^64 - 1), written in "
            "digits, got '-1'");
  EXPECT_EQ(ReadError("t_end_s: 10\nderived: 1\n"), "s.yaml:2: key 'sec.derived': unknown key (known here: colour, dt_s, fast, grid, inner, palette, seed, speed, t_end_s, threads)");
  // Another section's spelling: a field under another key, or not a key of this section.
  EXPECT_EQ(ReadError("length_s: 4\n", &s, nullptr, {.required = {"length_s"}, .keys = {{"t_end_s", "length_s"}}}), "");
  EXPECT_EQ(s.t_end_s, 4.0);
  EXPECT_NE(ReadError("t_end_s: 4\ncolour: red\n", nullptr, nullptr, {.skip = {"colour"}}).find("'sec.colour': unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace smc
