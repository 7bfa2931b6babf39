#pragma once
// Whole reports through the result store (pipeline/store/store.h, docs/result_store.md): a
// report whose inputs and code are those of a stored one is rewritten from the store instead of
// being computed again.
//
// What a report depends on is recorded, not declared (pipeline/common/input_log.h): the files
// read while its scenario loads (the scenario, the scenarios it names through sources,
// sea_from, summary_from or diagram.of, the model, the reference) and the files its job reads
// (a cited study, a model re-read for the rounding intervals), each with the SHA-256 of its
// bytes. The keys, all SHA-256:
//   name  = H(code, libraries, "name", scenario path)        -> the slot last stored for it
//   slot  = H(code, libraries, "slot", scenario path, the load-time reads)
//                                                            -> the job-time reads seen, each
//                                                               with the entry they gave
//   entry = H(slot, the job-time reads)                      -> the report (every file, the
//                                                               counts, the summary)
// A slot lists the last few job-time read sets; the first whose files still have their recorded
// digests is used. So a changed scenario, model or reference, or a changed study a report
// cites, recomputes exactly the reports that read it, and a changed binary (another build id)
// or library version recomputes every report.
//
// A reused report is byte for byte the stored one, except result.json's
// provenance.store = {"reused": true, "key", "computed_at_revision"} (a computed one carries
// {"reused": false, "key"}); the table.md header keeps the revision, time and host that
// computed it.
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>
#include <string>

#include "pipeline/runner/job.h"
#include "pipeline/store/result_key.h"
#include "pipeline/store/store.h"

namespace smc::periscope {
class SessionEntries;  // periscope/session_entries.h
}  // namespace smc::periscope

namespace smc::runner {

// Where the store is: --store DIR, otherwise the build's default (SMC_DEFAULT_STORE_DIR, under
// build/); off with --no-store or SMC_NO_STORE=1 (or any value but "" and "0").
struct StoreChoice {
  bool enabled = true;
  std::string dir;  // "" = the default
};
StoreChoice StoreChoiceFrom(const std::string& store_flag, bool no_store_flag);

// The store of `choice` (nullopt when it is off); StoreRefused as store::Store::Open.
std::optional<store::Store> OpenStore(const StoreChoice& choice);

// A key of the store for a result other than a report (an ensemble's members): SHA-256 of the
// code identity, the libraries, `kind` and `parts` (store/result_key.h).
using store::ResultKey;

// A scenario loaded with the reads that loading it made.
struct LoadedScenario {
  scenario::Scenario scenario;
  std::map<std::string, std::string> load_reads;  // absolute path -> SHA-256
};
LoadedScenario LoadScenarioRecorded(const std::string& file);

// How a report was obtained, for the reproduce log.
struct StoredRun {
  JobOutput output;
  bool reused = false;
  std::string why;  // "reused (stored at revision R)" or why it was computed
  std::string key;  // the entry's key ("" without a store)
  std::map<std::string, std::string> job_reads;  // the files the job read (path -> SHA-256)
};

class ReportStore {
 public:
  // Disabled (every report computed, nothing stored) when `choice.enabled` is false.
  explicit ReportStore(const StoreChoice& choice);

  bool enabled() const { return store_.has_value(); }
  const std::string& dir() const;

  // The stored report of `loaded` when there is one whose inputs are unchanged, otherwise
  // Compute. A store that cannot be read or written says so on stderr and the report is
  // computed: the store never makes a run fail.
  StoredRun Run(const LoadedScenario& loaded, periscope::Session& session) const;

  // Only the look-up (nullopt: it must be computed), for a caller that wants to know before
  // starting work (e.g. the renderer warm-up of `run`).
  std::optional<StoredRun> Lookup(const LoadedScenario& loaded) const;
  // RunJob(loaded.scenario, session), with the files it read recorded, and stored. With a
  // store, the session takes its calibrations and optima from it too (periscope/session_entries.h).
  StoredRun Compute(const LoadedScenario& loaded, periscope::Session& session) const;

 private:
  std::optional<store::Store> store_;
  std::shared_ptr<const periscope::SessionEntries> session_entries_;  // null without a store
};

// True when `dir` already holds exactly this report: the same files (and its marker) and no
// other entry, each byte for byte the same, except result.json's provenance.store (whether it
// was reused). Such a report is not rewritten: its files are already the stored bytes.
bool AlreadyInPlace(const std::string& dir, const JobOutput& o);

// Commits `o` into `dir` unless AlreadyInPlace; true when it wrote.
bool CommitUnlessInPlace(const std::string& dir, const JobOutput& o);

// The report's files and counts as bytes, and back (nullopt when `bytes` is not such a
// record); exact: Decode(Encode(o)) has o's files, title, summary, figures and counts.
std::string EncodeJobOutput(const JobOutput& o);
std::optional<JobOutput> DecodeJobOutput(const std::string& bytes);

}  // namespace smc::runner
