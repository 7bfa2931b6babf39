#pragma once
// Progress of parallel work on one stream (stderr). On a terminal every task in progress
// has its own line, redrawn in place below the permanent lines (four optimisations at once
// show four lines, not one line overwritten by four); on anything else (a log, a pipe)
// only permanent lines are written: one per milestone (a task finished, a run started).
// Every write is one call under a mutex, so lines of parallel tasks never mix.
#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace smc {

class ProgressBoard {
 public:
  // What a board and its tasks read the time from: the redraw throttle and a task's quiet
  // period and estimate. Empty: std::chrono::steady_clock::now (tests pass a clock they move).
  using Clock = std::function<std::chrono::steady_clock::time_point()>;

  // The board of a stream (one per stream for the process).
  static ProgressBoard& For(std::FILE* stream);

  explicit ProgressBoard(std::FILE* stream, Clock clock = {});
  bool terminal() const { return terminal_; }
  std::chrono::steady_clock::time_point Now() const;
  // The live line of task `label` (terminal only; at most 10 redraws a second).
  void Update(const std::string& label, const std::string& text);
  // Ends task `label`: its live line is replaced by the permanent `text` (every stream).
  void Finish(const std::string& label, const std::string& text);
  // A permanent line (a milestone, a note, an error).
  void Print(const std::string& text);

 private:
  void Redraw(const std::string& permanent);  // mutex held

  std::FILE* stream_;
  bool terminal_;
  Clock clock_;
  std::mutex mutex_;
  std::vector<std::pair<std::string, std::string>> live_;  // label, text
  std::size_t drawn_ = 0;                                  // live lines on screen
  std::chrono::steady_clock::time_point last_draw_{};
};

// Progress of one long computation of `total` steps (a wave-field table build) on a board, timed
// by the board's clock. Nothing is shown until it has run for `quiet_s` seconds (short computations stay silent).
// Then, on a terminal, a live line "label: done/total unit (p %)"; on anything else one
// permanent line per milestone: each quarter of the steps (25, 50, 75 %) and the end.
// Step() may be called as often as wanted (it is cheap; redraws are throttled by the board).
// With time_left, each text ends with the estimate ", about N s left" (elapsed / done x left).
class TaskProgress {
 public:
  TaskProgress(ProgressBoard& board, std::string label, std::size_t total, std::string unit,
               double quiet_s = 1.0, bool time_left = false);
  void Step(std::size_t done);
  // The end: when anything was shown, one permanent line "label: `summary`".
  void Finish(const std::string& summary);

 private:
  std::string Text(std::size_t done) const;

  ProgressBoard& board_;
  std::string label_, unit_;
  std::size_t total_;
  double quiet_s_;
  bool time_left_;
  std::chrono::steady_clock::time_point start_;
  bool shown_ = false;
  int quarters_printed_ = 0;  // non-terminal milestones written
};

}  // namespace smc
