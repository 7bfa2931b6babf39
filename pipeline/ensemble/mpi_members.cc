#include "pipeline/ensemble/mpi_members.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "pipeline/ensemble/member_json.h"
#include "pipeline/ensemble/mpi_plugin.h"

namespace smc::ensemble {
namespace {

// The MPI plugin (mpi_plugin.h), loaded on first use and kept for the process. RTLD_GLOBAL:
// OpenMPI loads its own components with dlopen, and they look up libmpi's symbols globally.
const SmcMpiPlugin& Plugin() {
  static const SmcMpiPlugin* plugin = [] {
    std::string tried;
    for (const char* name : {SMC_MPI_PLUGIN, "libsmc_mpi.so"}) {
      if (void* library = dlopen(name, RTLD_NOW | RTLD_GLOBAL)) {
        using Entry = const SmcMpiPlugin* (*)();
        if (auto entry = reinterpret_cast<Entry>(dlsym(library, kSmcMpiPluginSymbol))) return entry();
      }
      const char* why = dlerror();
      tried += std::string(tried.empty() ? "" : "; ") + name + (why ? std::string(": ") + why : "");
    }
    throw std::runtime_error("cannot load the MPI plugin (" + tried +
                             "); build the target smc_mpi and install OpenMPI (Debian libopenmpi-dev)");
  }();
  return *plugin;
}

void Check(int rc, const char* what) {
  if (rc != 0) throw std::runtime_error(std::string("MPI: ") + what + " failed (error " + std::to_string(rc) + ")");
}

}  // namespace

bool LaunchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

MpiContext MpiStart() {
  MpiContext c;
  Check(Plugin().start(&c.rank, &c.size), "MPI_Init");
  c.active = true;
  return c;
}

void MpiStop(const MpiContext& c) {
  if (c.active) Plugin().stop();
}

void MpiAbort(const MpiContext& c, int code) {
  if (c.active) Plugin().abort(code);
  std::exit(code);
}

std::vector<MemberResult> GatherMembers(const MpiContext& c, const std::vector<MemberResult>& local) {
  if (!c.active) return local;
  std::string text;
  for (const MemberResult& m : local) text += ToJson(m).dump() + "\n";
  char* gathered = nullptr;
  long long length = 0;
  const int rc = Plugin().gather(text.data(), static_cast<long long>(text.size()), &gathered, &length);
  if (rc == -1) throw std::runtime_error("MPI gather: more than 2 GB of member records; use shards");
  Check(rc, "the gather of the members");
  std::vector<MemberResult> out;
  if (c.rank != 0) return out;
  std::istringstream in(std::string(gathered, static_cast<std::size_t>(length)));
  Plugin().release(gathered);
  for (std::string line; std::getline(in, line);)
    out.push_back(MemberFromJson(nlohmann::json::parse(line)));
  std::sort(out.begin(), out.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.member < b.member; });
  return out;
}

}  // namespace smc::ensemble
