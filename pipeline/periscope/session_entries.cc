#include "pipeline/periscope/session_entries.h"

#include <cstdio>

#include "pipeline/common/progress.h"
#include "pipeline/periscope/session_codec.h"
#include "pipeline/store/result_key.h"

namespace smc::periscope {
namespace {

constexpr std::string_view kMagic = "smc-session-entry 1\n";

// One line on stderr, written at once (as the runner's Milestone: parallel jobs do not mix lines).
void Milestone(const std::string& line) { ProgressBoard::For(stderr).Print(line); }

// What the entry is, for the sentences on stderr: its kind (the Session key's first word) and
// the start of its store key.
std::string Named(const std::string& key) {
  return key.substr(0, key.find(' ')) + " " + SessionEntries::StoreKey(key).substr(0, 12);
}

void Unusable(const std::string& key, const std::string& why) {
  Milestone("store: the session entry " + Named(key) + " cannot be used (" + why + "); it is recomputed");
}

template <class T, class Decoder>
bool FindAs(const SessionEntries& entries, const std::string& key, T* out, const Decoder& decode) {
  const std::optional<std::string> text = entries.ValueText(key);
  if (!text) return false;
  std::string why;
  std::optional<T> value = decode(*text, &why);
  if (!value) {
    Unusable(key, "its value does not read back: " + why);
    return false;
  }
  *out = std::move(*value);
  return true;
}

}  // namespace

std::string SessionEntries::StoreKey(const std::string& key) { return store::ResultKey("session-entry", {key}); }

std::optional<std::string> SessionEntries::ValueText(const std::string& key) const {
  std::string problem;
  const std::optional<std::string> bytes = store_.Get(StoreKey(key), &problem);
  if (!problem.empty()) Milestone("store: " + problem);
  if (!bytes) return std::nullopt;
  const std::string key_line = std::to_string(key.size()) + "\n" + key + "\n";
  if (bytes->compare(0, kMagic.size(), kMagic) != 0 ||
      bytes->compare(kMagic.size(), key_line.size(), key_line) != 0) {
    Unusable(key, "its heading or key is not this entry's");
    return std::nullopt;
  }
  return bytes->substr(kMagic.size() + key_line.size());
}

void SessionEntries::Put(const std::string& key, const std::string& value_text) const {
  std::string payload(kMagic);
  payload += std::to_string(key.size()) + "\n" + key + "\n" + value_text;
  const std::string problem = store_.Put(StoreKey(key), payload);
  if (!problem.empty()) Milestone("store: could not keep " + Named(key) + " (" + problem + "); the run goes on");
}

bool SessionEntries::Find(const std::string& key, CalibrationResult* out) const {
  return FindAs(*this, key, out, DecodeCalibration);
}
bool SessionEntries::Find(const std::string& key, SharedCalibrationResult* out) const {
  return FindAs(*this, key, out, DecodeSharedCalibration);
}
bool SessionEntries::Find(const std::string& key, OptimisedDesign* out) const {
  return FindAs(*this, key, out, DecodeOptimisedDesign);
}
bool SessionEntries::Find(const std::string& key, DesignSpread* out) const {
  return FindAs(*this, key, out, DecodeDesignSpread);
}
bool SessionEntries::Find(const std::string& key, ReplicateSearch* out) const {
  return FindAs(*this, key, out, DecodeReplicateSearch);
}
void SessionEntries::Keep(const std::string& key, const CalibrationResult& value) const {
  Put(key, EncodeCalibration(value));
}
void SessionEntries::Keep(const std::string& key, const SharedCalibrationResult& value) const {
  Put(key, EncodeSharedCalibration(value));
}
void SessionEntries::Keep(const std::string& key, const OptimisedDesign& value) const {
  if (value.initial_report.samples || value.optimised_report.samples) return;  // not stored (codec)
  Put(key, EncodeOptimisedDesign(value));
}
void SessionEntries::Keep(const std::string& key, const DesignSpread& value) const {
  Put(key, EncodeDesignSpread(value));
}
void SessionEntries::Keep(const std::string& key, const ReplicateSearch& value) const {
  Put(key, EncodeReplicateSearch(value));
}

}  // namespace smc::periscope
