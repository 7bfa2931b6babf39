#include "pipeline/runner/report_store.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "pipeline/common/content_digest.h"
#include "pipeline/common/input_log.h"
#include "pipeline/report/provenance.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/periscope/session_entries.h"
#include "pipeline/store/result_key.h"

namespace smc::runner {
namespace {

namespace fs = std::filesystem;
using Reads = std::map<std::string, std::string>;
constexpr std::string_view kOutputMagic = "smc-report-output 1\n";
constexpr std::size_t kSlotCandidates = 8;  // job-time read sets remembered per slot

// SHA-256 of the file's bytes now ("" when it cannot be read: matches no recorded digest).
std::string DigestOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return in.bad() ? "" : Sha256Hex(bytes);
}

// The first of `reads` whose file no longer has its recorded digest ("" when none).
std::string FirstChanged(const Reads& reads) {
  for (const auto& [path, digest] : reads)
    if (DigestOf(path) != digest) return path;
  return "";
}

void AddReads(Sha256& h, const Reads& reads) {
  h.Field(std::to_string(reads.size()));
  for (const auto& [path, digest] : reads) h.Field(path).Field(digest);
}

using store::CodeHash;  // the build id, the library versions, then `what` (store/result_key.h)

std::string NameKey(const scenario::Scenario& s) { return CodeHash("name").Field(s.file).Hex(); }

std::string SlotKey(const LoadedScenario& l) {
  Sha256 h = CodeHash("slot");
  h.Field(l.scenario.file);
  AddReads(h, l.load_reads);
  return h.Hex();
}

std::string EntryKey(const std::string& slot, const Reads& job_reads) {
  Sha256 h;
  h.Field("entry").Field(slot);
  AddReads(h, job_reads);
  return h.Hex();
}

std::optional<nlohmann::json> GetJson(const store::Store& st, const std::string& key) {
  std::string problem;
  const std::optional<std::string> text = st.Get(key, &problem);
  if (!problem.empty()) Milestone("store: " + problem);
  if (!text) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    Milestone("store: the entry " + key + " is not the JSON it should be; it is recomputed");
    return std::nullopt;
  }
  return j;
}

void PutOrSay(const store::Store& st, const std::string& key, const std::string& payload) {
  const std::string problem = st.Put(key, payload);
  if (!problem.empty()) Milestone("store: could not keep a result (" + problem + "); the run goes on");
}

Reads ReadsFrom(const nlohmann::json& j) {
  Reads reads;
  if (j.is_object())
    for (const auto& [path, digest] : j.items())
      if (digest.is_string()) reads[path] = digest.get<std::string>();
  return reads;
}

// Why the report of `l` has no stored result, from the slot last stored under its name.
std::string WhyComputed(const store::Store& st, const LoadedScenario& l) {
  const std::optional<nlohmann::json> last = GetJson(st, NameKey(l.scenario));
  if (!last) return "no stored result of this build for " + l.scenario.file;
  const Reads before = ReadsFrom(last->value("load_reads", nlohmann::json::object()));
  for (const auto& [path, digest] : l.load_reads) {
    const auto it = before.find(path);
    if (it == before.end()) return path + " is read now and was not before";
    if (it->second != digest) return path + " changed";
  }
  for (const auto& [path, digest] : before)
    if (!l.load_reads.count(path)) return path + " is no longer read";
  return "an input it read while running changed";
}

JobOutput WithStoreProvenance(JobOutput out, const nlohmann::json& store_fields) {
  for (const auto& [name, content] : out.files.files())
    if (name == "result.json") {
      nlohmann::json result = nlohmann::json::parse(content);
      result["provenance"]["store"] = store_fields;
      out.files.Replace(name, result.dump(2) + "\n");
      break;
    }
  out.provenance["store"] = store_fields;
  return out;
}

}  // namespace

StoreChoice StoreChoiceFrom(const std::string& store_flag, bool no_store_flag) {
  StoreChoice c;
  c.dir = store_flag;
  const char* env = std::getenv("SMC_NO_STORE");
  const bool env_off = env && *env && std::string(env) != "0";
  c.enabled = !no_store_flag && !env_off;
  return c;
}

std::optional<store::Store> OpenStore(const StoreChoice& choice) {
  if (!choice.enabled) return std::nullopt;
  return store::Store::Open(choice.dir.empty() ? SMC_DEFAULT_STORE_DIR : choice.dir);
}

LoadedScenario LoadScenarioRecorded(const std::string& file) {
  InputLog log;
  LoadedScenario l;
  {
    const ScopedInputLog attach(&log);
    l.scenario = scenario::LoadScenario(file);
  }
  l.load_reads = log.reads();
  return l;
}

ReportStore::ReportStore(const StoreChoice& choice) : store_(OpenStore(choice)) {
  if (store_) session_entries_ = std::make_shared<const periscope::SessionEntries>(*store_);
}

const std::string& ReportStore::dir() const {
  static const std::string none;
  return store_ ? store_->dir() : none;
}

std::optional<StoredRun> ReportStore::Lookup(const LoadedScenario& l) const {
  if (!store_) return std::nullopt;
  const std::optional<nlohmann::json> slot = GetJson(*store_, SlotKey(l));
  if (!slot) return std::nullopt;
  for (const nlohmann::json& c : slot->value("candidates", nlohmann::json::array())) {
    if (!c.is_object() || !c.contains("entry") || !c["entry"].is_string()) continue;
    if (!FirstChanged(ReadsFrom(c.value("job_reads", nlohmann::json::object()))).empty()) continue;
    const std::string key = c["entry"].get<std::string>();
    std::string problem;
    const std::optional<std::string> bytes = store_->Get(key, &problem);
    if (!problem.empty()) Milestone("store: " + problem);
    std::optional<JobOutput> out = bytes ? DecodeJobOutput(*bytes) : std::nullopt;
    if (bytes && !out) Milestone("store: the entry " + key + " is not a report; it is recomputed");
    if (!out) continue;
    const std::string revision = c.value("revision", std::string("unknown"));
    StoredRun run;
    run.output = WithStoreProvenance(std::move(*out), {{"reused", true}, {"key", key},
                                                       {"computed_at_revision", revision}});
    run.reused = true;
    run.key = key;
    run.job_reads = ReadsFrom(c.value("job_reads", nlohmann::json::object()));
    run.why = "reused (computed at revision " + revision + ", key " + key.substr(0, 12) + ")";
    return run;
  }
  return std::nullopt;
}

StoredRun ReportStore::Run(const LoadedScenario& l, periscope::Session& session) const {
  if (std::optional<StoredRun> reused = Lookup(l)) return std::move(*reused);
  return Compute(l, session);
}

StoredRun ReportStore::Compute(const LoadedScenario& l, periscope::Session& session) const {
  StoredRun run;
  if (!store_) {
    InputLog log;
    {
      const ScopedInputLog attach(&log);  // what it read (smc_repro watch follows those files)
      run.output = RunJob(l.scenario, session);
    }
    run.job_reads = log.reads();
    run.why = "computed (no store)";
    return run;
  }
  run.why = "computed: " + WhyComputed(*store_, l);
  session.UseStore(session_entries_.get());
  InputLog log;
  const std::size_t untracked_before = UntrackedInputReads();
  {
    const ScopedInputLog attach(&log);
    run.output = RunJob(l.scenario, session);
  }
  const Reads job_reads = log.reads();
  run.job_reads = job_reads;
  const std::string slot_key = SlotKey(l);
  run.key = EntryKey(slot_key, job_reads);
  run.output = WithStoreProvenance(std::move(run.output), {{"reused", false}, {"key", run.key}});
  bool trusted = UntrackedInputReads() == untracked_before;
  for (const auto& [path, digest] : job_reads) trusted = trusted && digest.size() == 64;
  if (!trusted) {
    Milestone("store: " + l.scenario.name + " read a file the store could not follow; it is not kept");
    return run;
  }
  PutOrSay(*store_, run.key, EncodeJobOutput(run.output));
  nlohmann::json slot = GetJson(*store_, slot_key).value_or(nlohmann::json::object());
  nlohmann::json candidates = nlohmann::json::array();
  candidates.push_back({{"entry", run.key}, {"job_reads", job_reads},
                        {"revision", report::CollectProvenance().git_revision}});
  for (const auto& c : slot.value("candidates", nlohmann::json::array()))
    if (candidates.size() < kSlotCandidates && c.is_object() && c.value("entry", "") != run.key)
      candidates.push_back(c);
  PutOrSay(*store_, slot_key, nlohmann::json{{"candidates", candidates}}.dump());
  PutOrSay(*store_, NameKey(l.scenario), nlohmann::json{{"slot", slot_key}, {"load_reads", l.load_reads}}.dump());
  return run;
}

bool AlreadyInPlace(const std::string& dir, const JobOutput& o) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  std::size_t entries = 0;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) ++entries;
  if (ec || entries != o.files.files().size() + 1 || !fs::is_regular_file(fs::path(dir) / ".smc-report", ec))
    return false;
  for (const auto& [name, content] : o.files.files()) {
    const fs::path file = fs::path(dir) / name;
    if (!fs::is_regular_file(fs::symlink_status(file, ec))) return false;
    std::ifstream in(file, std::ios::binary);
    const std::string on_disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (on_disk == content) continue;
    if (name != "result.json") return false;
    nlohmann::json a = nlohmann::json::parse(on_disk, nullptr, false), b = nlohmann::json::parse(content, nullptr, false);
    if (a.is_discarded() || b.is_discarded() || !a.is_object() || !b.is_object()) return false;
    if (a.contains("provenance") && a["provenance"].is_object()) a["provenance"].erase("store");
    if (b.contains("provenance") && b["provenance"].is_object()) b["provenance"].erase("store");
    if (a != b) return false;
  }
  return true;
}

bool CommitUnlessInPlace(const std::string& dir, const JobOutput& o) {
  if (AlreadyInPlace(dir, o)) return false;
  o.files.Commit(dir);
  return true;
}

std::string EncodeJobOutput(const JobOutput& o) {
  const nlohmann::json meta = {
      {"result", o.result},         {"title", o.title},
      {"markdown", o.markdown},     {"summary", o.summary},
      {"figures", o.figures},       {"cells_compared", o.cells_compared},
      {"cells_exceeding", o.cells_exceeding}, {"solver_failures", o.solver_failures},
      {"not_converged", o.not_converged},     {"provenance", o.provenance}};
  const std::string meta_text = meta.dump();
  std::string bytes(kOutputMagic);
  bytes += "M " + std::to_string(meta_text.size()) + "\n" + meta_text + "\n";
  for (const auto& [name, content] : o.files.files())
    bytes += "F " + std::to_string(name.size()) + " " + std::to_string(content.size()) + "\n" + name +
             content + "\n";
  return bytes;
}

std::optional<JobOutput> DecodeJobOutput(const std::string& bytes) {
  if (bytes.rfind(kOutputMagic, 0) != 0) return std::nullopt;
  std::size_t at = kOutputMagic.size();
  JobOutput o;
  bool have_meta = false;
  try {
    while (at < bytes.size()) {
      const std::size_t eol = bytes.find('\n', at);
      if (eol == std::string::npos) return std::nullopt;
      const std::string head = bytes.substr(at, eol - at);
      std::size_t name_len = 0, len = 0, used = 0;
      if (head.rfind("M ", 0) == 0) {
        len = std::stoull(head.substr(2), &used);
      } else if (head.rfind("F ", 0) == 0) {
        name_len = std::stoull(head.substr(2), &used);
        len = std::stoull(head.substr(2 + used + 1));
      } else {
        return std::nullopt;
      }
      const std::size_t body = eol + 1;
      if (body + name_len + len + 1 > bytes.size() || bytes[body + name_len + len] != '\n') return std::nullopt;
      if (head[0] == 'M') {
        const nlohmann::json m = nlohmann::json::parse(bytes.substr(body, len));
        o.result = m.at("result");
        o.title = m.at("title").get<std::string>();
        o.markdown = m.at("markdown").get<std::string>();
        o.summary = m.at("summary").get<std::string>();
        o.figures = m.at("figures").get<std::vector<std::string>>();
        o.cells_compared = m.at("cells_compared").get<int>();
        o.cells_exceeding = m.at("cells_exceeding").get<int>();
        o.solver_failures = m.at("solver_failures").get<bool>();
        o.not_converged = m.at("not_converged").get<std::vector<std::string>>();
        o.provenance = m.at("provenance");
        have_meta = true;
      } else {
        o.files.Add(bytes.substr(body, name_len), bytes.substr(body + name_len, len));
      }
      at = body + name_len + len + 1;
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!have_meta) return std::nullopt;
  return o;
}

}  // namespace smc::runner
