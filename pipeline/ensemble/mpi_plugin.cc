// The MPI plugin (shared library smc_mpi): the only code that calls OpenMPI. See mpi_plugin.h.
#include "pipeline/ensemble/mpi_plugin.h"

// The C API only: the C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdlib>
#include <vector>

namespace {

int Start(int* rank, int* size) {
  int rc = MPI_Init(nullptr, nullptr);
  if (rc == MPI_SUCCESS) rc = MPI_Comm_rank(MPI_COMM_WORLD, rank);
  if (rc == MPI_SUCCESS) rc = MPI_Comm_size(MPI_COMM_WORLD, size);
  return rc;
}

int Stop() { return MPI_Finalize(); }

void Abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

int Gather(const char* text, long long length, char** out, long long* out_length) {
  *out = nullptr;
  *out_length = 0;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<long long> lengths(size);
  int rc = MPI_Gather(&length, 1, MPI_LONG_LONG, lengths.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (rc != MPI_SUCCESS) return rc;
  std::vector<int> counts(size), offsets(size);
  long long total = 0;
  if (rank == 0) {
    for (int r = 0; r < size; ++r) {
      // The caller aborts every rank on -1 (the others wait in MPI_Gatherv).
      if (lengths[r] > 0x7fffffffLL || total > 0x7fffffffLL) return -1;
      counts[r] = static_cast<int>(lengths[r]);
      offsets[r] = static_cast<int>(total);
      total += lengths[r];
    }
  }
  char* all = rank == 0 ? static_cast<char*>(std::malloc(total > 0 ? total : 1)) : nullptr;
  rc = MPI_Gatherv(text, static_cast<int>(length), MPI_CHAR, all, counts.data(), offsets.data(),
                   MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rc != MPI_SUCCESS || rank != 0) {
    std::free(all);
    return rc;
  }
  *out = all;
  *out_length = total;
  return 0;
}

void Release(char* buffer) { std::free(buffer); }

constexpr SmcMpiPlugin kPlugin{Start, Stop, Abort, Gather, Release};

}  // namespace

extern "C" const SmcMpiPlugin* smc_mpi_plugin() { return &kPlugin; }
