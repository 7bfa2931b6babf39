#include "pipeline/store/result_key.h"

#include "pipeline/report/provenance.h"
#include "pipeline/store/code_identity.h"

namespace smc::store {

Sha256 CodeHash(std::string_view what) {
  Sha256 h;
  h.Field("smc_repro report store 1").Field(CodeIdentity())
      .Field(report::CollectProvenance().libraries.dump()).Field(what);
  return h;
}

std::string ResultKey(std::string_view kind, const std::vector<std::string>& parts) {
  Sha256 h = CodeHash(kind);
  for (const std::string& p : parts) h.Field(p);
  return h.Hex();
}

}  // namespace smc::store
