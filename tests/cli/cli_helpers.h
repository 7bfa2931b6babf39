#pragma once
// Helpers of the command-line tests: run smc_repro (exit status, stdout, stderr), and
// write a variant of a shipped scenario into a temporary folder (its model and
// reference paths made absolute so that it resolves from there).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tests/support/referenced_scenarios.h"
#include "tests/support/scratch_dir.h"

namespace smc::cli_test {
namespace fs = std::filesystem;

inline std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Result {
  int status = -1;  // exit status; 128 + signal when killed by one
  std::string out, err;
};

// Runs `shell_args` after the smc_repro path through /bin/sh.
inline Result Repro(const std::string& shell_args, const fs::path& scratch,
                    const std::string& prefix = "") {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = prefix + std::string(SMC_REPRO_BIN) + " " + shell_args + " >" +
                          out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = Read(out);
  r.err = Read(err);
  return r;
}

// A fresh temporary folder per test.
inline fs::path Scratch(const std::string& name) {
  const fs::path d = test_support::TempPath("cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// scenarios/<base>.yaml with `from` replaced by `to` (when from is not empty), written as
// dir/<file>.yaml.
// A shipped scenario's text with its "../" paths (model, reference) made absolute.
inline std::string WithAbsolutePaths(std::string text) {
  const std::string root = std::string(SMC_SOURCE_ROOT) + "/";
  for (std::size_t p; (p = text.find(": ../")) != std::string::npos;) text.replace(p, 5, ": " + root);
  return text;
}

inline std::string Variant(const fs::path& dir, const std::string& file, const std::string& base,
                           const std::string& from = "", const std::string& to = "") {
  std::string text = WithAbsolutePaths(Read(fs::path(SMC_SOURCE_ROOT) / "scenarios" / (base + ".yaml")));
  if (!from.empty()) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) return "";
    text.replace(pos, from.size(), to);
  }
  const fs::path path = dir / (file + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

// Variant, and beside it the scenarios it names (sea_from, sources, approach_from:
// referenced_scenarios.h), their paths made absolute too.
inline std::string VariantWithReferences(const fs::path& dir, const std::string& file,
                                         const std::string& base, const std::string& from = "",
                                         const std::string& to = "") {
  const std::string path = Variant(dir, file, base, from, to);
  if (!path.empty())
    test_support::CopyReferencedScenarios(fs::path(SMC_SOURCE_ROOT) / "scenarios" / (base + ".yaml"),
                                          path, WithAbsolutePaths);
  return path;
}

// The 1-based line of the first line of scenarios/<base>.yaml holding `needle`; 0 if none.
inline int LineOf(const std::string& base, const std::string& needle) {
  std::ifstream in(fs::path(SMC_SOURCE_ROOT) / "scenarios" / (base + ".yaml"));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

// table.md without its provenance sentence (revision, time, host).
inline std::string WithoutProvenance(std::string md) {
  const auto pos = md.find(". Revision ");
  if (pos != std::string::npos) md.erase(pos, md.find('\n', pos) - pos);
  return md;
}

// Every entry under `dir`: relative path -> content ("<dir>" for folders).
inline std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    t[fs::relative(e.path(), dir).string()] = e.is_directory() ? "<dir>" : Read(e.path());
  return t;
}

}  // namespace smc::cli_test
