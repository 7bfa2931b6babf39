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

// What a first use of each library added to smc_repro's mapped address space (VmSize at the
// end of `run` of figure28 / figure27 against table13 on Debian 12, Mesa 22.3 llvmpipe with
// its rasteriser threads and their malloc arenas, Graphviz 2.42 with pango, cairo and
// fontconfig and the threads pango starts), with a margin: 650 MiB and 30 MiB (plus a thread's
// stack and arena), measured; below these, the libraries crashed or aborted under a limit.
inline constexpr std::uint64_t kOsMesaAddressSpace = 768ull << 20;   // the first figure
inline constexpr std::uint64_t kOsMesaLaterAddressSpace = 96ull << 20;  // each later figure
inline constexpr std::uint64_t kGraphvizAddressSpace = 128ull << 20;  // each diagram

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
