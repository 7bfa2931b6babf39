#include "pipeline/report/provenance.h"

#include <ceres/version.h>
#include <unistd.h>

#include <Eigen/Core>
#include <array>
#include <boost/version.hpp>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <yaml-cpp/yaml.h>

namespace smc::report {
namespace {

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

std::string DebianVersion(const std::string& package) {
  const std::string v = Shell("dpkg-query -W -f='${Version}' " + package + " 2>/dev/null");
  return v.empty() ? "unknown" : v;
}

Provenance Collect() {
  Provenance p;
  const std::string root = SMC_SOURCE_ROOT;
  std::string rev = Shell("git -C '" + root + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (rev.empty()) rev = "unknown";
  else if (!Shell("git -C '" + root + "' status --porcelain --untracked-files=no -- pipeline models scenarios CMakeLists.txt 2>/dev/null").empty())
    rev += "-dirty";
  p.git_revision = rev;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  p.host = host;
  p.libraries["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." +
                         std::to_string(EIGEN_MAJOR_VERSION) + "." +
                         std::to_string(EIGEN_MINOR_VERSION);
  p.libraries["ceres"] = CERES_VERSION_STRING;
  p.libraries["boost"] = BOOST_LIB_VERSION;
  p.libraries["nlohmann_json"] = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                 std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  for (const char* pkg : {"libyaml-cpp-dev", "libslicot-dev", "libnlopt-cxx-dev", "libosmesa6-dev",
                          "libfreetype-dev", "libpng-dev", "libcli11-dev"})
    p.libraries[pkg] = DebianVersion(pkg);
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
