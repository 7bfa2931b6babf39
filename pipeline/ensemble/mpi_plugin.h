#pragma once
// The C interface between mpi_members.cc and the MPI plugin (mpi_plugin.cc, built as the
// shared library smc_mpi, which alone links OpenMPI). The plugin is loaded with dlopen by
// the first MpiStart(): a process that never runs MPI (every `smc_repro run`, `--help`,
// the tests) does not load libmpi and its dependencies at start-up.
extern "C" {

struct SmcMpiPlugin {
  // MPI_Init on the world communicator; sets *rank and *size. Returns an MPI error code.
  int (*start)(int* rank, int* size);
  // MPI_Finalize.
  int (*stop)();
  // MPI_Abort on the world communicator (does not return).
  void (*abort)(int code);
  // Gathers every rank's bytes on rank 0, in rank order. On rank 0, *out receives a buffer
  // of *out_length bytes (malloc'd; free it with release); other ranks get nullptr and 0.
  // Returns 0, an MPI error code, or -1 when the total exceeds what MPI_Gatherv can count.
  int (*gather)(const char* text, long long length, char** out, long long* out_length);
  void (*release)(char* buffer);
};

// The plugin's one exported symbol.
const SmcMpiPlugin* smc_mpi_plugin();
}

// Name of the symbol above, for dlsym.
inline constexpr const char* kSmcMpiPluginSymbol = "smc_mpi_plugin";
