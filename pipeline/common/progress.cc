#include "pipeline/common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

namespace smc {

ProgressBoard& ProgressBoard::For(std::FILE* stream) {
  static std::mutex m;
  static std::map<std::FILE*, std::unique_ptr<ProgressBoard>> boards;
  const std::lock_guard<std::mutex> lock(m);
  auto& b = boards[stream];
  if (!b) b = std::make_unique<ProgressBoard>(stream);
  return *b;
}

ProgressBoard::ProgressBoard(std::FILE* stream, Clock clock)
    : stream_(stream),
      terminal_(stream != nullptr && isatty(fileno(stream)) == 1),
      clock_(std::move(clock)) {}

std::chrono::steady_clock::time_point ProgressBoard::Now() const {
  return clock_ ? clock_() : std::chrono::steady_clock::now();
}

void ProgressBoard::Redraw(const std::string& permanent) {
  std::string out;
  if (terminal_ && drawn_ > 0) out += "\x1b[" + std::to_string(drawn_) + "A\r\x1b[J";
  out += permanent;
  if (terminal_) {
    for (const auto& [label, text] : live_) out += text + "\n";
    drawn_ = live_.size();
  }
  std::fputs(out.c_str(), stream_);
  std::fflush(stream_);
  last_draw_ = Now();
}

void ProgressBoard::Update(const std::string& label, const std::string& text) {
  if (!terminal_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = std::find_if(live_.begin(), live_.end(), [&](const auto& l) { return l.first == label; });
  const bool fresh = it == live_.end();
  if (fresh) live_.emplace_back(label, text);
  else it->second = text;
  if (fresh || Now() - last_draw_ > std::chrono::milliseconds(100))
    Redraw("");
}

void ProgressBoard::Finish(const std::string& label, const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  live_.erase(std::remove_if(live_.begin(), live_.end(), [&](const auto& l) { return l.first == label; }),
              live_.end());
  Redraw(text + "\n");
}

void ProgressBoard::Print(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Redraw(text + "\n");
}

TaskProgress::TaskProgress(ProgressBoard& board, std::string label, std::size_t total,
                           std::string unit, double quiet_s, bool time_left)
    : board_(board),
      label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      quiet_s_(quiet_s),
      time_left_(time_left),
      start_(board.Now()) {}

std::string TaskProgress::Text(std::size_t done) const {
  const int percent = total_ > 0 ? static_cast<int>(100.0 * double(done) / double(total_)) : 100;
  std::string text = label_ + ": " + std::to_string(done) + "/" + std::to_string(total_) + " " +
                     unit_ + " (" + std::to_string(percent) + " %)";
  if (time_left_ && done > 0 && done <= total_) {
    const std::chrono::duration<double> elapsed = board_.Now() - start_;
    const double left_s = elapsed.count() / double(done) * double(total_ - done);
    text += ", about " + std::to_string(static_cast<long long>(std::lround(left_s))) + " s left";
  }
  return text;
}

void TaskProgress::Step(std::size_t done) {
  if (!shown_) {
    const std::chrono::duration<double> elapsed = board_.Now() - start_;
    if (elapsed.count() < quiet_s_) return;
    shown_ = true;
  }
  if (board_.terminal()) {
    board_.Update(label_, Text(done));
    return;
  }
  const int quarters = total_ > 0 ? static_cast<int>(4 * done / total_) : 4;
  if (quarters > quarters_printed_ && quarters < 4) {
    quarters_printed_ = quarters;
    board_.Print(Text(done));
  }
}

void TaskProgress::Finish(const std::string& summary) {
  if (!shown_) {
    const std::chrono::duration<double> elapsed = board_.Now() - start_;
    shown_ = elapsed.count() >= quiet_s_;
  }
  if (shown_) board_.Finish(label_, label_ + ": " + summary);
}

}  // namespace smc
