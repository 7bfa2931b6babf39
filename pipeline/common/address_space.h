#pragma once
// Failing cleanly under an address-space limit (ulimit -v, RLIMIT_AS) before loading the
// libraries that do not: OSMesa's llvmpipe (LLVM, and a rasteriser thread per core) and
// Graphviz's cairo / pango / fontconfig plugins. They do not check their allocations or
// their threads: when the limit is reached inside them the process segfaults (fontconfig,
// via pango) or GLib aborts ("Error creating thread", SIGTRAP, exit status 133). So the
// callers reserve, just before they load or call such a library, the address space it
// takes at most (measured, see the constants below) and give up with a ResourceError
// (exit status 3, the system's reason) when that cannot be mapped.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace smc {

// A resource the system refused (address space, threads): exit status 3.
class ResourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a first use of each library added to smc_repro's mapped address space, measured as
// the VmPeak of `run --no-store` of figure28 against table13 on Debian 12 (Mesa 22.3
// llvmpipe, Graphviz 2.42 with pango, cairo and fontconfig), with a margin. llvmpipe starts
// one rasteriser thread per CPU, and each thread maps its stack (8 MiB) and, at its first
// allocation, a malloc arena (64 MiB, mapped as 128 MiB and trimmed): the first figure took
// 518, 650, 938 and 1185 MiB with 1, 2, 4 and 8 threads (LP_NUM_THREADS). Below these, the
// libraries crashed or aborted under a limit. A later figure reuses the context and its
// threads: 30 MiB (plus a thread's stack and arena); a diagram about 30 MiB and pango's threads.
inline constexpr std::uint64_t kOsMesaBaseAddressSpace = 512ull << 20;     // the first figure ...
inline constexpr std::uint64_t kOsMesaPerThreadAddressSpace = 144ull << 20;  // ... per rasteriser thread
inline constexpr std::uint64_t kOsMesaLaterAddressSpace = 96ull << 20;  // each later figure
inline constexpr std::uint64_t kGraphvizAddressSpace = 128ull << 20;  // each diagram

// The rasteriser threads llvmpipe starts for a context: LP_NUM_THREADS when it is a whole
// number (0: none, the drawing thread rasterises), else one per online CPU; at most 32
// (Mesa's LP_MAX_THREADS). `lp_num_threads` is the variable's value or nullptr.
unsigned LlvmpipeThreads(const char* lp_num_threads, long online_cpus);

// The address space the first figure needs with `rasteriser_threads` llvmpipe threads.
std::uint64_t OsMesaFirstFigureAddressSpace(unsigned rasteriser_threads);

// Under an address-space limit only (nothing is done without one): holds one process-wide
// lock for its lifetime, so that two libraries never count the same headroom, and throws
// ResourceError naming `what` unless `bytes` more of address space can be mapped now (a
// PROT_NONE probe, unmapped at once). The callers hold it while they load or use the
// library.
class AddressSpaceGate {
 public:
  AddressSpaceGate(std::uint64_t bytes, const std::string& what);
  ~AddressSpaceGate();
  AddressSpaceGate(const AddressSpaceGate&) = delete;
  AddressSpaceGate& operator=(const AddressSpaceGate&) = delete;

 private:
  bool locked_ = false;
};

// True when the process runs under an address-space limit (RLIMIT_AS).
bool AddressSpaceLimited();

}  // namespace smc
