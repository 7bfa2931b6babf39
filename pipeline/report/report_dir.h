#pragma once
// A report is assembled in memory and committed at once: its files are written
// into a temporary sibling folder which is then renamed over the target, so an
// interrupted or failed run never leaves a half-written report.
#include <string>
#include <utility>
#include <vector>

namespace smc::report {

class ReportDir {
 public:
  void Add(std::string name, std::string content);
  // Binary content (PNG): the same call, bytes in a string.
  void Commit(const std::string& out_dir) const;
  const std::vector<std::pair<std::string, std::string>>& files() const { return files_; }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// Writes one file through a temporary name and a rename.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace smc::report
