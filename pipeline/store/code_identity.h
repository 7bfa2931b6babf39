#pragma once
// The identity of the code that computes a stored result: the GNU build id of the binary (or
// shared object) this function is linked into, which the linker derives from the whole of its
// code, so a changed binary never reuses an entry of another. When the binary carries no build
// id, the SHA-256 of its file stands in.
#include <string>

namespace smc::store {

// "build-id:<hex>" or "file-sha256:<hex>"; computed once per process.
const std::string& CodeIdentity();

}  // namespace smc::store
