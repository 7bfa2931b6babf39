#include "pipeline/runner/watch.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <variant>

#include "pipeline/common/file_watch.h"
#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/diff/report_diff.h"
#include "pipeline/render/figure.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/runner/reproduce.h"

namespace smc::runner {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::atomic<bool> stop_requested{false};
extern "C" void RequestStop(int) { stop_requested = true; }

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = RequestStop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: the wait for events returns at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  return (ec ? fs::path(path) : abs).lexically_normal().string();
}

// A scenario file's last state.
struct Watched {
  std::string file;                 // as listed: <scenarios>/<x>.yaml
  std::set<std::string> reads;      // absolute paths its report read (its own file too)
  bool loaded = false;              // its last load succeeded
  scenario::Scenario scenario;      // as last loaded
  JobOutput index_entry;            // title, summary and figures of its last report
};

// What one refresh of a scenario gave: its run, or the error that stopped it.
struct Refreshed {
  std::optional<LoadedScenario> loaded;
  std::optional<StoredRun> run;
  std::string error;
  double seconds = 0.0;
};

// "+12.3 %" between two numbers as text; "" when either is not a number.
std::string RelativeMove(const std::string& from, const std::string& to, double* size) {
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double a = std::strtod(from.c_str(), &end_a), b = std::strtod(to.c_str(), &end_b);
  if (end_a == from.c_str() || end_b == to.c_str() || !std::isfinite(a) || !std::isfinite(b)) return "";
  *size = a == 0.0 ? (b == 0.0 ? 0.0 : INFINITY) : std::fabs((b - a) / a);
  if (!std::isfinite(*size)) return "from 0";
  std::ostringstream s;
  s.precision(3);
  s << (b >= a ? "+" : "-") << 100.0 * *size << " %";
  return s.str();
}

// Where a change sits, kept short for one line.
std::string Short(const std::string& text, std::size_t limit = 60) {
  return text.size() <= limit ? text : text.substr(0, limit - 3) + "...";
}

// The report's own numbers (table.csv, result.json) rank before its plotted data.
bool IsTableCell(const diff::Change& c) {
  const std::string name = fs::path(c.file).filename().string();
  return name == "table.csv" || name == "result.json";
}

// One line: what changed in a report, and the (at most three) numbers of its tables that moved
// most (relative change; a number that was 0 ranks last), or of its plotted data when its tables
// did not move.
std::string ChangeSummary(const diff::TreeDiff& d) {
  if (d.Equal()) return "no cell changed";
  std::set<std::string> files;
  int numbers = 0;
  struct Move {
    bool table;
    double size;
    std::string text;
  };
  std::vector<Move> moves;
  for (const diff::Change& c : d.changes) {
    files.insert(c.file);
    if (c.type != diff::Change::Type::kNumber) continue;
    ++numbers;
    double size = 0.0;
    const std::string move = RelativeMove(c.old_text, c.new_text, &size);
    if (!move.empty())
      moves.push_back({IsTableCell(c), std::isfinite(size) ? size : -1.0,
                       c.file + " " + Short(c.where) + ": " + c.old_text + " -> " + c.new_text + " (" + move + ")"});
  }
  std::ostringstream s;
  s << d.changes.size() << " changed cells (" << numbers << " numbers beyond tolerance) in " << files.size()
    << " files";
  std::stable_sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) {
    return a.table != b.table ? a.table : a.size > b.size;
  });
  for (std::size_t i = 0; i < moves.size() && i < 3; ++i) s << (i == 0 ? "; moved most: " : "; ") << moves[i].text;
  return s.str();
}

class Watcher {
 public:
  Watcher(const WatchOptions& options, const ReportStore& store, std::ostream& out)
      : options_(options), store_(store), out_(out),
        scratch_(fs::temp_directory_path() / ("smc_watch_" + std::to_string(getpid()))) {}
  ~Watcher() {
    std::error_code ec;
    fs::remove_all(scratch_, ec);  // this process's own scratch folder
  }

  // The first pass: every scenario of the folder.
  void Start() {
    const std::vector<std::string> files = ScenarioFiles(options_.scenarios_dir);
    report::CheckFileTarget((fs::path(options_.out) / "index.md").string(), kIndexHeading);
    for (const auto& f : files) watched_[Absolute(f)].file = f;
    Refresh(files);
  }

  // The reports that read a file of `changed`, new scenario files, removed ones.
  void Pass(const std::set<std::string>& changed) {
    std::vector<std::string> affected;
    for (const std::string& path : changed) {
      const bool is_scenario = fs::path(path).parent_path() == fs::path(Absolute(options_.scenarios_dir)) &&
                               fs::path(path).extension() == ".yaml";
      std::error_code ec;
      if (is_scenario && !fs::exists(path, ec) && watched_.count(path)) {
        out_ << "watch: " << watched_[path].file << " was removed; its report is left as it was\n";
        watched_.erase(path);
      } else if (is_scenario && !watched_.count(path) && fs::exists(path, ec)) {
        watched_[path].file = (fs::path(options_.scenarios_dir) / fs::path(path).filename()).string();
      }
    }
    for (const auto& [abs, w] : watched_) {
      bool hit = !w.loaded && changed.count(abs);
      for (const std::string& path : changed) hit = hit || w.reads.count(path);
      if (hit || w.reads.empty()) affected.push_back(w.file);
    }
    if (affected.empty()) return;
    Refresh(affected);
  }

  // Every folder holding a file some report read, and the scenarios folder.
  void WatchFolders(FileWatch& fw) const {
    fw.WatchFolder(options_.scenarios_dir);
    for (const auto& [abs, w] : watched_)
      for (const std::string& path : w.reads) fw.WatchFolder(fs::path(path).parent_path().string());
  }

 private:
  void Refresh(const std::vector<std::string>& files) {
    const auto refreshed = ParallelMap(files, options_.jobs, [this](const std::string& f) { return Run(f); });
    for (std::size_t i = 0; i < files.size(); ++i) Commit(watched_[Absolute(files[i])], refreshed[i]);
    WriteIndex();
    out_.flush();
  }

  Refreshed Run(const std::string& file) {
    Refreshed r;
    const auto t0 = Clock::now();
    try {
      r.loaded = LoadScenarioRecorded(file);
      report::CheckReportTarget((fs::path(options_.out) / r.loaded->scenario.name).string());
      r.run = store_.Run(*r.loaded, session_);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }

  void Commit(Watched& w, const Refreshed& r) {
    w.reads.insert(Absolute(w.file));
    if (r.loaded)
      for (const auto& [path, digest] : r.loaded->load_reads) w.reads.insert(path);
    if (!r.error.empty()) {
      w.loaded = false;
      out_ << "error: " << w.file << ": " << r.error << " (still watching)\n";
      return;
    }
    for (const auto& [path, digest] : r.run->job_reads) w.reads.insert(path);
    const std::string name = r.loaded->scenario.name;
    for (const auto& [abs, other] : watched_)
      if (&other != &w && other.loaded && other.scenario.name == name) {
        out_ << "error: " << w.file << ": the name '" << name << "' is also " << other.file << "'s (still watching)\n";
        w.loaded = false;
        return;
      }
    const fs::path target = fs::path(options_.out) / name;
    std::string summary;
    try {
      summary = CommitAndCompare(target, r.run->output, r.run->reused);
    } catch (const std::exception& e) {
      out_ << "error: " << w.file << ": " << e.what() << " (still watching)\n";
      return;
    }
    w.loaded = true;
    w.scenario = r.loaded->scenario;
    w.index_entry.title = r.run->output.title;
    w.index_entry.summary = r.run->output.summary;
    w.index_entry.figures = r.run->output.figures;
    std::ostringstream line;
    line.precision(3);
    line << name << ": " << (r.run->reused ? "reused" : "recomputed") << " in " << r.seconds << " s ("
         << r.run->why << "); " << summary;
    out_ << line.str() << "\n";
  }

  // Commits the report and says how it differs from the one it replaced.
  std::string CommitAndCompare(const fs::path& target, const JobOutput& o, bool reused) {
    if (reused && AlreadyInPlace(target.string(), o)) return "no cell changed (the report in place is the stored one)";
    std::error_code ec;
    fs::remove_all(scratch_, ec);
    const bool had_report = report::IsReportFolder(target.string());
    fs::create_directories(scratch_ / "old");
    fs::create_directories(scratch_ / "new");
    if (had_report) fs::copy(target, scratch_ / "old" / target.filename(), fs::copy_options::recursive);
    o.files.CheckTarget(target.string());
    o.files.Commit(target.string());
    if (!had_report) return "a new report";
    fs::copy(target, scratch_ / "new" / target.filename(), fs::copy_options::recursive);
    return ChangeSummary(diff::DiffTrees((scratch_ / "old").string(), (scratch_ / "new").string()));
  }

  void WriteIndex() {
    std::vector<scenario::Scenario> scenarios;
    std::vector<JobOutput> outputs;
    for (const auto& [abs, w] : watched_)
      if (w.loaded) {
        scenarios.push_back(w.scenario);
        outputs.push_back(w.index_entry);
      }
    const std::string index = IndexMarkdown(scenarios, outputs);
    if (index == last_index_) return;
    try {
      const std::string path = (fs::path(options_.out) / "index.md").string();
      report::CheckFileTarget(path, kIndexHeading);
      report::WriteFileAtomically(path, index);
      last_index_ = index;
    } catch (const std::exception& e) {
      out_ << "error: " << e.what() << " (still watching)\n";
    }
  }

  const WatchOptions& options_;
  const ReportStore& store_;
  std::ostream& out_;
  fs::path scratch_;
  periscope::Session session_;  // shared by every pass: its entries are keyed by content
  std::map<std::string, Watched> watched_;  // by the scenario file's absolute path
  std::string last_index_;
};

}  // namespace

int RunWatch(const WatchOptions& options, const ReportStore& store, std::ostream& out) {
  InstallStopHandlers();
  const render::RendererWarmUp warm_up = render::PrepareRenderer();  // OSMesa and LLVM stay loaded
  Watcher watcher(options, store, out);
  watcher.Start();
  FileWatch fw(options.poll);
  watcher.WatchFolders(fw);
  out << "watch: watching " << options.scenarios_dir << " and the files its reports read ("
      << (fw.polling() ? "polling" : "inotify") << "), reports in " << options.out
      << (store.enabled() ? ", result store " + store.dir() : ", no result store") << "; Ctrl-C ends\n";
  out.flush();
  for (int pass = 0; !stop_requested && (options.max_passes <= 0 || pass < options.max_passes);) {
    const std::set<std::string> changed = fw.Wait(std::chrono::milliseconds(250));
    if (changed.empty() || stop_requested) continue;
    watcher.Pass(changed);
    watcher.WatchFolders(fw);
    ++pass;
  }
  out << "watch: stopped\n";
  return 0;
}

}  // namespace smc::runner
