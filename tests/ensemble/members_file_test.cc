// Members files (shards, checkpoints; shards.h) under hostile conditions: everything read
// back is validated against its header (file and line named), every write is checked (a
// failure leaves every member written before it, complete), resuming keeps the file in
// place and never touches a file beside it; FIFOs and devices are refused, never read.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/ensemble/shards.h"
#include "pipeline/report/report_dir.h"
#include "tests/support/scratch_dir.h"

namespace smc::ensemble {
namespace {
namespace fs = std::filesystem;

MembersFileHeader TwoByTwo(std::uint64_t members = 4, std::uint64_t shard = 0, std::uint64_t shards = 1) {
  MembersFileHeader h;
  h.scenario = "hostile";
  h.fingerprint = Fingerprint("hostile scenario");
  h.seed = 11;
  h.members = members;
  h.shard = shard;
  h.shards = shards;
  h.cases = 2;
  h.designs = 2;
  return h;
}

MemberResult Sample(std::uint64_t index, std::size_t cases = 2, std::size_t designs = 2) {
  MemberResult m;
  m.member = index;
  for (std::size_t c = 0; c < cases; ++c) {
    m.factors.push_back(MemberFactors{});
    std::vector<Record> row(designs);
    for (std::size_t d = 0; d < designs; ++d) {
      row[d].metrics.status = MemberStatus::kOk;
      row[d].metrics.rms_about_command_ft = 0.5 + double(index) + 0.1 * double(c) + 0.01 * double(d);
    }
    m.records.push_back(row);
  }
  return m;
}

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class MembersFileTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::TempPath("members_file_" +
                                  std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of `h` with members `indices` (the header and one line each).
  std::string Text(const MembersFileHeader& h, const std::vector<MemberResult>& members) {
    const fs::path p = dir_ / "scratch.jsonl";
    fs::remove(p);
    {
      std::vector<MemberResult> done;
      MembersWriter w(p.string(), h, false, &done);
      for (const auto& m : members) w.Append(m);
      w.Close();
    }
    const std::string text = ReadBytes(p);
    fs::remove(p);
    return text;
  }
  // The message of the InputError that parsing `text` throws ("" and a failure when none).
  static std::string Refusal(const std::string& text) {
    try {
      ParseMembersFile("f.jsonl", text);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text.substr(0, 400);
    return "";
  }
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
  static std::string Join(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
  }
  fs::path dir_;
};

TEST_F(MembersFileTest, AWrittenFileReadsBackWhole) {
  const std::string text = Text(TwoByTwo(), {Sample(2), Sample(0)});
  const MembersFile f = ParseMembersFile("f.jsonl", text);
  EXPECT_EQ(f.header.cases, 2u);
  ASSERT_EQ(f.members.size(), 2u);
  EXPECT_EQ(f.members[0].member, 2u);
  EXPECT_EQ(f.lines, (std::vector<std::uint64_t>{2, 3}));
  EXPECT_FALSE(f.torn_last_line);
  EXPECT_EQ(f.good_bytes, text.size());
}

TEST_F(MembersFileTest, BadHeadersAreRefusedNamingTheKey) {
  const std::string text = Text(TwoByTwo(), {});
  const auto header = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(Refusal(header("\"members\":4", "\"members\":0")).find("f.jsonl:1: key 'members': a whole number >= 1"),
            std::string::npos);
  EXPECT_NE(Refusal(header("\"shard\":0", "\"shard\":1")).find("key 'shard': a shard below shards (1)"),
            std::string::npos);
  EXPECT_NE(Refusal(header("\"cases\":2", "\"cases\":0")).find("key 'cases'"), std::string::npos);
  EXPECT_NE(Refusal(header("\"seed\":11", "\"seed\":-11")).find("key 'seed'"), std::string::npos);
  EXPECT_NE(Refusal(header("\"seed\":11", "\"seed\":11,\"extra\":1")).find("unknown key 'extra'"), std::string::npos);
  EXPECT_NE(Refusal(header("\"ensemble_members_file\":2", "\"ensemble_members_file\":1")).find("older smc_repro"),
            std::string::npos);
  EXPECT_NE(Refusal("").find("the file is empty"), std::string::npos);
  EXPECT_NE(Refusal("{\"ensemble_members_file\"").find("ends in a newline"), std::string::npos);
  EXPECT_NE(Refusal(std::string(100000, '[') + "\n").find("f.jsonl:1: key 'header'"), std::string::npos);
}

TEST_F(MembersFileTest, MemberLinesAreValidatedAgainstTheHeader) {
  const MembersFileHeader h = TwoByTwo(4, 1, 2);  // members [2, 4)
  // Empty case and design lists (merge read past their end), more cases than the scenario.
  const std::string good = Text(h, {Sample(2)});
  EXPECT_NE(Refusal(good + MemberLine(h, Sample(3, 0, 2)) + "\n").find("f.jsonl:3: key 'cases': 2 cases"),
            std::string::npos);
  EXPECT_NE(Refusal(good + MemberLine(h, Sample(3, 2, 0)) + "\n").find("f.jsonl:3: key 'designs': 2 designs"),
            std::string::npos);
  EXPECT_NE(Refusal(good + MemberLine(h, Sample(3, 3, 2)) + "\n").find("got 3"), std::string::npos);
  // Outside the shard's range, twice.
  EXPECT_NE(Refusal(good + MemberLine(h, Sample(1)) + "\n").find("a member of shard 1/2, in [2, 4), got 1"),
            std::string::npos);
  EXPECT_NE(Refusal(good + MemberLine(h, Sample(2)) + "\n").find("member 2 is also on line 2"),
            std::string::npos);
  // A line of another run (another seed: another fingerprint), and an edited number.
  MembersFileHeader other = h;
  other.seed = 12;
  other.fingerprint = Fingerprint("hostile scenario, seed 12");
  EXPECT_NE(Refusal(good + MemberLine(other, Sample(3)) + "\n").find("f.jsonl:3: key 'check'"), std::string::npos);
  std::vector<std::string> lines = Lines(good);
  lines[1].replace(lines[1].find("2.5"), 3, "2.6");
  EXPECT_NE(Refusal(Join(lines)).find("copied from another run or changed"), std::string::npos);
  // Not JSON, not an object, a line without its check, a blank line before the last.
  EXPECT_NE(Refusal(good + "{\"member\": 3\n").find("f.jsonl:3: key 'member': one JSON object"), std::string::npos);
  EXPECT_NE(Refusal(good + "[1, 2]\n").find("one JSON object"), std::string::npos);
  EXPECT_NE(Refusal(good + ToJson(Sample(3)).dump() + "\n").find("key 'check'"), std::string::npos);
  EXPECT_NE(Refusal(good + "\n" + MemberLine(h, Sample(3)) + "\n").find("f.jsonl:3"), std::string::npos);
}

TEST_F(MembersFileTest, AWholeNumberFieldHoldingADoubleOrANegativeNumberIsRefused) {
  // With a valid check (as a crafted file could have): 1e300 or -1 as a member index or a
  // step count is refused, never cast (a cast of an out-of-range double is undefined).
  const MembersFileHeader h = TwoByTwo();
  const std::string good = Text(h, {});
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"member", 1e300}, {"member", -1}, {"member", 2.5}, {"sea_seed", -3}}) {
    SCOPED_TRACE(key + " = " + value.dump());
    nlohmann::json j = ToJson(Sample(1));
    j[key] = value;
    const std::string check = Fingerprint(h.fingerprint + "\n" + j.dump());
    j["check"] = check;
    EXPECT_NE(Refusal(good + j.dump() + "\n").find("'" + key + "' is not a whole number in range"), std::string::npos);
  }
  nlohmann::json j = ToJson(Sample(1));
  j["cases"][0]["designs"][0]["rhs_evaluations"] = 1e300;
  const std::string check = Fingerprint(h.fingerprint + "\n" + j.dump());
  j["check"] = check;
  EXPECT_NE(Refusal(good + j.dump() + "\n").find("'rhs_evaluations' is not a whole number"), std::string::npos);
}

TEST_F(MembersFileTest, OnlyALastLineWithoutItsNewlineIsTorn) {
  const MembersFileHeader h = TwoByTwo();
  const std::string good = Text(h, {Sample(0)});
  const std::string line = MemberLine(h, Sample(1));
  const MembersFile f = ParseMembersFile("f.jsonl", good + line.substr(0, line.size() / 2));
  EXPECT_TRUE(f.torn_last_line);
  EXPECT_EQ(f.members.size(), 1u);
  EXPECT_EQ(f.good_bytes, good.size());
  // A complete last line that is bad is an error, not a torn line.
  EXPECT_NE(Refusal(good + line.substr(0, line.size() / 2) + "\n").find("f.jsonl:3"), std::string::npos);
}

TEST_F(MembersFileTest, ARefusedFileLeavesNoDescriptorOpen) {
  // Found by the checkpoint fuzzer: every refused resume leaked its descriptor.
  const auto open_fds = [] { return std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator{}); };
  const fs::path p = dir_ / "ck.jsonl";
  std::ofstream(p, std::ios::binary) << Text(TwoByTwo(), {Sample(0)});
  MembersFileHeader other = TwoByTwo();
  other.seed = 99;
  const auto before = open_fds();
  for (int i = 0; i < 50; ++i) {
    std::vector<MemberResult> done;
    EXPECT_THROW({ MembersWriter w(p.string(), other, false, &done); }, InputError);
  }
  EXPECT_EQ(open_fds(), before);
}

TEST_F(MembersFileTest, FifosAndDevicesAreRefusedWithoutReading) {
  const fs::path fifo = dir_ / "fifo.jsonl";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : std::vector<std::string>{fifo.string(), "/dev/zero", dir_.string()}) {
    SCOPED_TRACE(p);
    try {
      ReadMembersFile(p);
      ADD_FAILURE() << "read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a regular file"), std::string::npos) << e.what();
    }
    std::vector<MemberResult> done;
    EXPECT_THROW({ MembersWriter w(p, TwoByTwo(), false, &done); }, InputError);
  }
}

TEST_F(MembersFileTest, AFailedWriteIsAnIoErrorAndKeepsTheMembersBefore) {
  // The file-size limit makes the third append fail as a full disk would (EFBIG).
  const fs::path p = dir_ / "ck.jsonl";
  const MembersFileHeader h = TwoByTwo();
  const std::size_t room = Text(h, {Sample(0), Sample(1)}).size() + 10;
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{room, room};
    setrlimit(RLIMIT_FSIZE, &limit);
    std::vector<MemberResult> done;
    MembersWriter w(p.string(), h, false, &done);
    w.Append(Sample(0));
    w.Append(Sample(1));
    int code = 0;
    try {
      w.Append(Sample(2));
    } catch (const report::OutputIoError& e) {
      code = std::string(e.what()).find("File too large") != std::string::npos ? 10 : 11;
    }
    try {
      w.Append(Sample(3));  // and every later one
      code = 12;
    } catch (const report::OutputIoError&) {
    }
    if (!w.failed()) code = 13;
    try {
      w.Close();
      code = 14;
    } catch (const report::OutputIoError&) {
    }
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 10);
  const MembersFile f = ReadMembersFile(p.string());
  EXPECT_EQ(f.members.size(), 2u);
  EXPECT_FALSE(f.torn_last_line);  // the partial line was cut off
}

TEST_F(MembersFileTest, ResumeCutsATornLineInPlaceAndTouchesNothingBeside) {
  const fs::path p = dir_ / "ck.jsonl";
  const MembersFileHeader h = TwoByTwo();
  const std::string good = Text(h, {Sample(0), Sample(1)});
  const std::string torn = MemberLine(h, Sample(2)).substr(0, 40);
  std::ofstream(p, std::ios::binary) << good << torn;
  std::ofstream(dir_ / "ck.jsonl.tmp", std::ios::binary) << "my own file";
  struct stat before {};
  stat(p.c_str(), &before);
  std::vector<MemberResult> done;
  {
    MembersWriter w(p.string(), h, false, &done);
    EXPECT_TRUE(w.resumed());
    w.Append(Sample(2));
    w.Close();
  }
  EXPECT_EQ(done.size(), 2u);
  struct stat after {};
  stat(p.c_str(), &after);
  EXPECT_EQ(after.st_ino, before.st_ino);  // appended in place
  EXPECT_EQ(ReadBytes(p), good + MemberLine(h, Sample(2)) + "\n");
  EXPECT_EQ(ReadBytes(dir_ / "ck.jsonl.tmp"), "my own file");
}

TEST_F(MembersFileTest, RerunningFailedMembersKeepsALinkALinkAndTheFileBesideIt) {
  const fs::path real = dir_ / "data" / "ck.jsonl", link = dir_ / "ck.jsonl";
  fs::create_directories(real.parent_path());
  const MembersFileHeader h = TwoByTwo();
  MemberResult failed = Sample(1);
  failed.records[0][0].metrics.SetStatusText("max steps exceeded");
  std::ofstream(real, std::ios::binary) << Text(h, {Sample(0), failed});
  fs::create_symlink(real, link);
  std::ofstream(dir_ / "ck.jsonl.tmp") << "mine";
  std::ofstream(real.parent_path() / "ck.jsonl.tmp") << "mine too";
  std::vector<MemberResult> done;
  {
    MembersWriter w(link.string(), h, /*rerun_failed=*/true, &done);
    EXPECT_EQ(w.dropped_failed(), 1u);
    w.Append(Sample(1));
    w.Close();
  }
  EXPECT_EQ(done.size(), 1u);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(ReadBytes(real), Text(h, {Sample(0), Sample(1)}));
  EXPECT_EQ(ReadBytes(dir_ / "ck.jsonl.tmp"), "mine");
  EXPECT_EQ(ReadBytes(real.parent_path() / "ck.jsonl.tmp"), "mine too");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(real.parent_path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"ck.jsonl", "ck.jsonl.tmp"}));  // no temporary left
  // A link to nothing is refused, and stays as it was.
  fs::create_symlink(dir_ / "absent.jsonl", dir_ / "dangling.jsonl");
  EXPECT_THROW({ MembersWriter w((dir_ / "dangling.jsonl").string(), h, false, &done); }, report::OutputRefused);
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.jsonl"));
  EXPECT_FALSE(fs::exists(dir_ / "absent.jsonl"));
}

TEST_F(MembersFileTest, AFileOfAnotherRunIsRefusedUntouched) {
  const fs::path p = dir_ / "ck.jsonl";
  const std::string text = Text(TwoByTwo(), {Sample(0)});
  std::ofstream(p, std::ios::binary) << text;
  MembersFileHeader other = TwoByTwo();
  other.designs = 3;
  std::vector<MemberResult> done;
  try {
    MembersWriter w(p.string(), other, false, &done);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another run (designs 2 (this run's: 3))"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadBytes(p), text);
}

TEST_F(MembersFileTest, MergeNamesTheFileOfAnotherRunAndTheMissingMember) {
  const MembersFileHeader h0 = TwoByTwo(4, 0, 2), h1 = TwoByTwo(4, 1, 2);
  const MembersFile a = ParseMembersFile("a", Text(h0, {Sample(0), Sample(1)}));
  const MembersFile b = ParseMembersFile("b", Text(h1, {Sample(2)}));
  try {
    MergeMembers({"a", "b"}, {a, b}, TwoByTwo());
    FAIL() << "merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("member 3 of 4 is in none of the files"), std::string::npos) << e.what();
  }
  MembersFileHeader seed12 = TwoByTwo();
  seed12.seed = 12;
  try {
    MergeMembers({"a", "b"}, {a, b}, seed12);
    FAIL() << "merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a:1: key 'header'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed 11 (this run's: 12)"), std::string::npos) << e.what();
  }
}

TEST(ShardText, WholeNumbersOverTheFullRangeAndNoWrapAround) {
  std::uint64_t i = 0, n = 0;
  ParseShard("18446744073709551614/18446744073709551615", &i, &n);
  EXPECT_EQ(n, 18446744073709551615ull);
  for (const char* bad : {"0/18446744073709551616", "18446744073709551616/1", "0/0", "+1/3", " 1/3", "1/3 "})
    EXPECT_THROW(ParseShard(bad, &i, &n), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace smc::ensemble
