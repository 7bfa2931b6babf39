#include "pipeline/ensemble/mpi_members.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "pipeline/ensemble/member_json.h"

#include <mpi.h>

namespace smc::ensemble {

bool LaunchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

MpiContext MpiStart() {
  MpiContext c;
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size);
  c.active = true;
  return c;
}

void MpiStop(const MpiContext& c) {
  if (c.active) MPI_Finalize();
}

void MpiAbort(const MpiContext& c, int code) {
  if (c.active) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::vector<MemberResult> GatherMembers(const MpiContext& c, const std::vector<MemberResult>& local) {
  if (!c.active) return local;
  std::string text;
  for (const MemberResult& m : local) text += ToJson(m).dump() + "\n";
  long long length = static_cast<long long>(text.size());
  std::vector<long long> lengths(c.size);
  MPI_Gather(&length, 1, MPI_LONG_LONG, lengths.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<int> counts(c.size), offsets(c.size);
  std::string all;
  if (c.rank == 0) {
    long long total = 0;
    for (int r = 0; r < c.size; ++r) {
      if (lengths[r] > 0x7fffffffLL || total > 0x7fffffffLL)
        throw std::runtime_error("MPI gather: more than 2 GB of member records; use shards");
      counts[r] = static_cast<int>(lengths[r]);
      offsets[r] = static_cast<int>(total);
      total += lengths[r];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(text.data(), static_cast<int>(length), MPI_CHAR, all.data(), counts.data(),
              offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<MemberResult> out;
  if (c.rank != 0) return out;
  std::istringstream in(all);
  for (std::string line; std::getline(in, line);)
    out.push_back(MemberFromJson(nlohmann::json::parse(line)));
  std::sort(out.begin(), out.end(),
            [](const MemberResult& a, const MemberResult& b) { return a.member < b.member; });
  return out;
}

}  // namespace smc::ensemble
