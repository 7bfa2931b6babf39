#pragma once
// Provenance carried by every report: git revision, library versions, host, time.
#include <nlohmann/json.hpp>
#include <string>

namespace smc::report {

struct Provenance {
  std::string git_revision;  // "abc123" or "abc123-dirty"; "unknown" outside a checkout
  std::string host;
  std::string started_utc;   // ISO 8601
  double wall_time_s = 0.0;
  double process_time_s = 0.0;
  nlohmann::json libraries;  // name -> version
};

// Collected once per process (git, dpkg look-ups are cached).
Provenance CollectProvenance();
nlohmann::json ToJson(const Provenance& p);
std::string NowUtc();

}  // namespace smc::report
