#include "pipeline/store/code_identity.h"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "pipeline/common/content_digest.h"

namespace smc::store {
namespace {

struct Search {
  const void* address;  // a function of this object
  std::string build_id;
};

// The NT_GNU_BUILD_ID note of the loaded object that contains search->address.
int FindBuildId(dl_phdr_info* info, size_t, void* data) {
  auto* search = static_cast<Search*>(data);
  const auto address = reinterpret_cast<ElfW(Addr)>(search->address);
  bool contains = false;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const ElfW(Addr) start = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && address >= start && address < start + ph.p_memsz) contains = true;
  }
  if (!contains) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const char* name = p + sizeof(ElfW(Nhdr));
      const char* desc = name + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        static constexpr char kHex[] = "0123456789abcdef";
        for (unsigned k = 0; k < note->n_descsz; ++k) {
          const auto b = static_cast<unsigned char>(desc[k]);
          search->build_id += kHex[b >> 4];
          search->build_id += kHex[b & 15];
        }
        return 1;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 1;  // the object, without a build id
}

std::string Compute() {
  Search search{reinterpret_cast<const void*>(&CodeIdentity), ""};
  dl_iterate_phdr(FindBuildId, &search);
  if (!search.build_id.empty()) return "build-id:" + search.build_id;
  Dl_info info{};
  const char* file = dladdr(reinterpret_cast<const void*>(&CodeIdentity), &info) && info.dli_fname
                         ? info.dli_fname
                         : "/proc/self/exe";
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "file-sha256:" + Sha256Hex(bytes);
}

}  // namespace

const std::string& CodeIdentity() {
  static const std::string identity = Compute();
  return identity;
}

}  // namespace smc::store
