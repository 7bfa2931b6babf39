#pragma once
// The keys of the results kept in the store (store.h, docs/result_store.md) that are not whole
// reports: an ensemble's members, the Session's entries (periscope/session_entries.h). Each is
// SHA-256 of the code identity (code_identity.h), the libraries the binary runs with (their
// versions, report/provenance.h), the kind of result and its parts; the report store's own keys
// (runner/report_store.cc) start from the same CodeHash.
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/common/content_digest.h"

namespace smc::store {

// The code and what it links at run time: the build id and the library versions, then `what`.
Sha256 CodeHash(std::string_view what);

// A key of the store for a result other than a report: SHA-256 of the code identity, the
// libraries, `kind` and `parts`.
std::string ResultKey(std::string_view kind, const std::vector<std::string>& parts);

}  // namespace smc::store
