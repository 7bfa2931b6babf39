#include "pipeline/report/provenance.h"

#include <ceres/version.h>
#include <unistd.h>

#include <Eigen/Core>
#include <array>
#include <boost/version.hpp>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <mutex>

#include "pipeline/report/git_state.h"

namespace smc::report {
namespace {

// The Debian packages whose versions every report records (the -dev package is the
// version the binary was built against).
constexpr const char* kDebianPackages[] = {"libyaml-cpp-dev", "libslicot-dev",  "libnlopt-cxx-dev",
                                           "libosmesa6-dev",  "libfreetype-dev", "libpng-dev",
                                           "libcli11-dev"};
// Tracked paths whose changes make the revision "-dirty".
const std::vector<std::string> kDirtyPaths = {"pipeline", "models", "scenarios", "CMakeLists.txt"};

// Only when the build's records are missing or stale (see git_state.h): the same
// look-ups as the records, by subprocess.
std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string GitRevisionBySubprocess(const std::string& root) {
  std::string rev = Shell("git -C '" + root + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (rev.empty()) return "unknown";
  if (!Shell("git -C '" + root + "' status --porcelain --untracked-files=no -- pipeline models scenarios CMakeLists.txt 2>/dev/null").empty())
    rev += "-dirty";
  return rev;
}

std::string GitRevision(const std::string& root, const std::string& records) {
  const GitState g = ReadGitState(root, kDirtyPaths, ReadHeadTreeSnapshot(records + "/head_tree.txt"));
  switch (g.status) {
    case GitState::Status::kKnown: return g.revision.substr(0, 12) + (g.dirty ? "-dirty" : "");
    case GitState::Status::kNoCheckout: return "unknown";
    case GitState::Status::kNeedsGit: break;
  }
  return GitRevisionBySubprocess(root);
}

// "<package>=<version>" lines written by the build (record_libraries.cmake).
nlohmann::json DebianVersions(const std::string& records) {
  nlohmann::json v = nlohmann::json::object();
  std::ifstream in(records + "/libraries.txt");
  for (std::string line; std::getline(in, line);)
    if (const auto eq = line.find('='); eq != std::string::npos)
      v[line.substr(0, eq)] = line.substr(eq + 1);
  for (const char* pkg : kDebianPackages)
    if (!v.contains(pkg)) {
      const std::string version = Shell(std::string("dpkg-query -W -f='${Version}' ") + pkg + " 2>/dev/null");
      v[pkg] = version.empty() ? "unknown" : version;
    }
  return v;
}

Provenance Collect() {
  Provenance p;
  p.git_revision = GitRevision(SMC_SOURCE_ROOT, SMC_PROVENANCE_RECORDS);
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  p.host = host;
  p.libraries = DebianVersions(SMC_PROVENANCE_RECORDS);
  p.libraries["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." +
                         std::to_string(EIGEN_MAJOR_VERSION) + "." +
                         std::to_string(EIGEN_MINOR_VERSION);
  p.libraries["ceres"] = CERES_VERSION_STRING;
  p.libraries["boost"] = BOOST_LIB_VERSION;
  p.libraries["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  p.libraries["compiler"] = std::string("g++ ") + __VERSION__;
  return p;
}

}  // namespace

std::string NowUtc() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Provenance CollectProvenance() {
  static std::once_flag once;
  static Provenance cached;
  std::call_once(once, [] { cached = Collect(); });
  Provenance p = cached;
  p.started_utc = NowUtc();
  return p;
}

nlohmann::json ToJson(const Provenance& p) {
  return {{"git_revision", p.git_revision},   {"host", p.host},
          {"started_utc", p.started_utc},     {"wall_time_s", p.wall_time_s},
          {"process_time_s", p.process_time_s}, {"libraries", p.libraries}};
}

}  // namespace smc::report
