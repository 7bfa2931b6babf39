// Progress on stderr (README.md, running a scenario; pipeline/common/progress.h): on a terminal (a pty
// here) every task in progress has its own line (four optimisations show four lines, not
// one line overwritten by four) and a finished task leaves one permanent line; on anything
// else (a file) only one line per milestone is written.
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/common/progress.h"
#include "pipeline/optimise/optimiser.h"

namespace smc {
namespace {

// What a terminal shows after `bytes`: text, "\r", "\n", ESC[nA (up), ESC[J (erase below).
std::vector<std::string> Screen(const std::string& bytes) {
  std::vector<std::string> lines(1);
  size_t row = 0, col = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    const char ch = bytes[i];
    if (ch == '\x1b' && i + 1 < bytes.size() && bytes[i + 1] == '[') {
      size_t j = i + 2, n = 0;
      while (j < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[j])))
        n = n * 10 + static_cast<size_t>(bytes[j++] - '0');
      EXPECT_LT(j, bytes.size());
      if (bytes[j] == 'A') row = row >= std::max<size_t>(n, 1) ? row - std::max<size_t>(n, 1) : 0;
      else if (bytes[j] == 'J') {
        lines[row].resize(std::min(col, lines[row].size()));
        lines.resize(row + 1);
      } else ADD_FAILURE() << "unexpected escape " << bytes.substr(i, j - i + 1);
      i = j;
    } else if (ch == '\r') {
      col = 0;
    } else if (ch == '\n') {
      if (++row == lines.size()) lines.emplace_back();
      col = 0;
    } else {
      std::string& l = lines[row];
      if (col < l.size()) l[col] = ch;
      else l.append(col - l.size(), ' ').push_back(ch);
      ++col;
    }
  }
  if (lines.back().empty()) lines.pop_back();  // the cursor's empty line
  return lines;
}

class Pty {
 public:
  Pty() {
    EXPECT_EQ(openpty(&master_, &slave_, nullptr, nullptr, nullptr), 0);
    termios t{};
    tcgetattr(slave_, &t);
    t.c_oflag &= ~static_cast<tcflag_t>(OPOST);  // bytes as written (no \n -> \r\n)
    tcsetattr(slave_, TCSANOW, &t);
    file_ = fdopen(slave_, "w");
  }
  // Left open: ProgressBoard::For keeps one board per FILE* for the process's life, and a
  // closed FILE*'s address may be reused by the next stream.
  ~Pty() = default;
  std::FILE* file() { return file_; }
  // Everything written so far.
  std::string Drain() {
    std::fflush(file_);
    pollfd p{master_, POLLIN, 0};
    while (poll(&p, 1, 50) > 0 && (p.revents & POLLIN)) {
      char buf[4096];
      const ssize_t n = read(master_, buf, sizeof buf);
      if (n <= 0) break;
      all_.append(buf, static_cast<size_t>(n));
    }
    return all_;
  }

 private:
  int master_ = -1, slave_ = -1;
  std::FILE* file_ = nullptr;
  std::string all_;
};

std::string ReadBack(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  return out;
}

const std::vector<std::string> kCases = {"ss3_head basic", "ss3_beam basic", "ss4_head basic",
                                         "ss4_beam basic"};

TEST(TerminalProgress, FourOptimisationsShowFourLinesThenOnePermanentLineEach) {
  Pty pty;
  ASSERT_TRUE(ProgressBoard::For(pty.file()).terminal());
  std::vector<std::function<void(const opt::Progress&)>> show;
  for (const auto& c : kCases) show.push_back(opt::TerminalProgress(c, pty.file()));
  ProgressBoard::For(pty.file()).Print("running table15 (optimisation)");
  for (size_t i = 0; i < kCases.size(); ++i) show[i](opt::Progress{int(i) + 1, std::nullopt, 0.5, true, false});
  std::vector<std::string> screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 5u) << pty.Drain();
  EXPECT_EQ(screen[0], "running table15 (optimisation)");
  for (size_t i = 0; i < kCases.size(); ++i)
    EXPECT_EQ(screen[i + 1], "  [" + kCases[i] + "] eval " + std::to_string(i + 1) + "  best -  last 0.5");

  // Four threads at once, as the runner optimises the four cases: every line stays whole.
  std::vector<std::thread> threads;
  for (size_t i = 0; i < kCases.size(); ++i)
    threads.emplace_back([&, i] {
      for (int e = 2; e <= 200; ++e) show[i](opt::Progress{e, 0.25, 0.5, true, false});
    });
  for (auto& t : threads) t.join();
  screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 5u);
  for (size_t i = 0; i < kCases.size(); ++i)
    EXPECT_EQ(screen[i + 1].rfind("  [" + kCases[i] + "] eval ", 0), 0u) << screen[i + 1];

  // The second case finishes first: its permanent line goes above the three live ones.
  show[1](opt::Progress{57, 0.3412, 0.3551, true, true});
  screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 5u);
  EXPECT_EQ(screen[1], "  [ss3_beam basic] eval 57  best 0.3412  last 0.3551");
  EXPECT_EQ(screen[2].rfind("  [ss3_head basic] eval ", 0), 0u) << screen[2];
  EXPECT_EQ(screen[3].rfind("  [ss4_head basic] eval ", 0), 0u) << screen[3];
  EXPECT_EQ(screen[4].rfind("  [ss4_beam basic] eval ", 0), 0u) << screen[4];
  for (size_t i : {0u, 2u, 3u}) show[i](opt::Progress{60 + int(i), 0.3, 0.3, true, true});
  screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 5u) << pty.Drain();
  EXPECT_EQ(screen[1], "  [ss3_beam basic] eval 57  best 0.3412  last 0.3551");
  EXPECT_EQ(screen[2], "  [ss3_head basic] eval 60  best 0.3  last 0.3");
  EXPECT_EQ(screen[3], "  [ss4_head basic] eval 62  best 0.3  last 0.3");
  EXPECT_EQ(screen[4], "  [ss4_beam basic] eval 63  best 0.3  last 0.3");
}

TEST(TerminalProgress, NotATerminalGetsOneLinePerFinishedOptimisation) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ASSERT_FALSE(ProgressBoard::For(f).terminal());
  std::vector<std::function<void(const opt::Progress&)>> show;
  for (const auto& c : kCases) show.push_back(opt::TerminalProgress(c, f));
  for (int e = 1; e < 50; ++e)
    for (auto& s : show) s(opt::Progress{e, 0.25, 0.5, true, false});
  ProgressBoard::For(f).Print("note: a milestone");
  for (size_t i = 0; i < show.size(); ++i) show[i](opt::Progress{50, 0.25, 0.5, true, true});
  EXPECT_EQ(ReadBack(f),
            "note: a milestone\n"
            "  [ss3_head basic] eval 50  best 0.25  last 0.5\n"
            "  [ss3_beam basic] eval 50  best 0.25  last 0.5\n"
            "  [ss4_head basic] eval 50  best 0.25  last 0.5\n"
            "  [ss4_beam basic] eval 50  best 0.25  last 0.5\n");  // f stays open (see Pty)
}

// A clock the test moves by hand (ProgressBoard::Clock): no test waits for real time.
struct ManualClock {
  std::chrono::steady_clock::time_point now{};
  ProgressBoard::Clock Clock() {
    return [this] { return now; };
  }
  void Advance(double s) {
    now += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
  }
};

// What a TaskProgress of 8 components on a file (not a terminal) prints when every step is
// reported and then "built", with `quiet_s` seconds of silence allowed before the first line.
// Each step takes `step_s` seconds of the board's clock.
std::string EightStepsOnAFile(const std::string& name, double quiet_s, double step_s = 0.0) {
  std::FILE* f = std::tmpfile();
  if (f == nullptr) return "<no temporary file>";
  ManualClock clock;
  ProgressBoard board(f, clock.Clock());
  TaskProgress p(board, name, 8, "components", quiet_s);
  for (size_t i = 1; i <= 8; ++i) {
    clock.Advance(step_s);
    p.Step(i);
  }
  p.Finish("built");
  const std::string out = ReadBack(f);
  std::fclose(f);
  return out;
}

TEST(TaskProgress, NotATerminalGetsOneLinePerQuarterAndTheEnd) {
  EXPECT_EQ(EightStepsOnAFile("wave field ss4_head (seed 3)", 0.0),
            "wave field ss4_head (seed 3): 2/8 components (25 %)\n"
            "wave field ss4_head (seed 3): 4/8 components (50 %)\n"
            "wave field ss4_head (seed 3): 6/8 components (75 %)\n"
            "wave field ss4_head (seed 3): built\n");
}

// With time_left (ensemble members in `run` / `reproduce`): each line ends with the estimate,
// elapsed / done x left: 10 s a member, so 60 s left after 2 of 8.
TEST(TaskProgress, TimeLeftEndsEachLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ManualClock clock;
  ProgressBoard board(f, clock.Clock());
  TaskProgress p(board, "robustness_periscope", 8, "members", 0.0, true);
  for (size_t i = 1; i <= 8; ++i) {
    clock.Advance(10.0);
    p.Step(i);
  }
  p.Finish("8 members run");
  const std::string out = ReadBack(f);
  std::fclose(f);
  EXPECT_EQ(out,
            "robustness_periscope: 2/8 members (25 %), about 60 s left\n"
            "robustness_periscope: 4/8 members (50 %), about 40 s left\n"
            "robustness_periscope: 6/8 members (75 %), about 20 s left\n"
            "robustness_periscope: 8 members run\n");
}

TEST(TaskProgress, ShortWorkIsSilent) {
  EXPECT_EQ(EightStepsOnAFile("wave field", 3600.0), "");
  EXPECT_EQ(EightStepsOnAFile("wave field", 1.0, 0.1), "");  // 0.8 s in all: under the quiet second
}

TEST(TaskProgress, TheFirstLineComesAfterTheQuietPeriod) {
  // 1 s a step, 2.5 s of quiet: step 3 is the first past it, so the 25 % line (step 2) is never
  // written and the first line is the one of step 3.
  EXPECT_EQ(EightStepsOnAFile("wave field", 2.5, 1.0),
            "wave field: 3/8 components (37 %)\n"
            "wave field: 4/8 components (50 %)\n"
            "wave field: 6/8 components (75 %)\n"
            "wave field: built\n");
}

TEST(TaskProgress, TerminalShowsALiveLineReplacedByTheEnd) {
  Pty pty;
  ManualClock clock;
  ProgressBoard board(pty.file(), clock.Clock());
  ASSERT_TRUE(board.terminal());
  TaskProgress p(board, "wave field ss3_head (seed 0)", 400, "components", 0.0);
  p.Step(1);
  std::vector<std::string> screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 1u);
  EXPECT_EQ(screen[0], "wave field ss3_head (seed 0): 1/400 components (0 %)");
  const std::string drawn = pty.Drain();
  p.Step(100);  // within the board's redraw throttle (10 a second): not drawn
  EXPECT_EQ(pty.Drain(), drawn);
  clock.Advance(0.15);  // past it
  p.Step(200);
  screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 1u);
  EXPECT_EQ(screen[0], "wave field ss3_head (seed 0): 200/400 components (50 %)");
  p.Finish("built");
  screen = Screen(pty.Drain());
  ASSERT_EQ(screen.size(), 1u);
  EXPECT_EQ(screen[0], "wave field ss3_head (seed 0): built");
}

}  // namespace
}  // namespace smc
