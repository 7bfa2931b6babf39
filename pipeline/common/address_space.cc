#include "pipeline/common/address_space.h"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace smc {
namespace {

// The process's mapped address space (VmSize), in bytes; 0 when unknown.
std::uint64_t MappedBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  const int got = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  return got == 1 ? pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE)) : 0;
}

std::mutex& GateMutex() {
  static std::mutex m;
  return m;
}

std::string MiB(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

unsigned LlvmpipeThreads(const char* lp_num_threads, long online_cpus) {
  constexpr unsigned kMaxThreads = 32;  // Mesa's LP_MAX_THREADS
  long threads = online_cpus > 0 ? online_cpus : 1;
  if (lp_num_threads != nullptr && *lp_num_threads != '\0') {
    char* end = nullptr;
    errno = 0;
    const long set = std::strtol(lp_num_threads, &end, 10);
    if (errno == 0 && *end == '\0' && set >= 0) threads = set;
  }
  return static_cast<unsigned>(threads < static_cast<long>(kMaxThreads) ? threads : kMaxThreads);
}

std::uint64_t OsMesaFirstFigureAddressSpace(unsigned rasteriser_threads) {
  return kOsMesaBaseAddressSpace + rasteriser_threads * kOsMesaPerThreadAddressSpace;
}

bool AddressSpaceLimited() {
  rlimit limit{};
  return getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
}

AddressSpaceGate::AddressSpaceGate(std::uint64_t bytes, const std::string& what) {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
  GateMutex().lock();
  locked_ = true;
  void* probe = mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (probe != MAP_FAILED) {
    munmap(probe, bytes);
    return;
  }
  const int err = errno;
  GateMutex().unlock();
  locked_ = false;
  throw ResourceError("not enough address space to load " + what + " safely: it needs about " + MiB(bytes) +
                      " more, the process maps " + MiB(MappedBytes()) + " of its limit of " +
                      MiB(static_cast<std::uint64_t>(limit.rlim_cur)) + " (ulimit -v): " + std::strerror(err));
}

AddressSpaceGate::~AddressSpaceGate() {
  if (locked_) GateMutex().unlock();
}

}  // namespace smc
