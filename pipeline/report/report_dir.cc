#include "pipeline/report/report_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace smc::report {
namespace fs = std::filesystem;

void ReportDir::Add(std::string name, std::string content) {
  files_.emplace_back(std::move(name), std::move(content));
}

namespace {
void WriteAll(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}
}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const fs::path tmp = target.string() + ".tmp-" + std::to_string(getpid());
  WriteAll(tmp, content);
  fs::rename(tmp, target);
}

void ReportDir::Commit(const std::string& out_dir) const {
  const fs::path target = fs::path(out_dir).lexically_normal();
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string suffix = ".tmp-" + std::to_string(getpid());
  const fs::path tmp = target.string() + suffix;
  const fs::path old = target.string() + ".old" + suffix;
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    for (const auto& [name, content] : files_) WriteAll(tmp / name, content);
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  if (fs::exists(target)) fs::rename(target, old);
  fs::rename(tmp, target);
  fs::remove_all(old);
}

}  // namespace smc::report
