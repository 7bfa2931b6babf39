#include "pipeline/report/report_marker.h"

#include <algorithm>
#include <sstream>

namespace smc::report {
namespace {

constexpr const char* kFirstLine =
    "smc_repro report folder: the next run writing here replaces it as a whole.";
constexpr const char* kListLine =
    "It writes only the files listed below and refuses this folder while it holds anything else.";

}  // namespace

std::string MarkerText(const std::vector<std::string>& names) {
  std::vector<std::string> sorted = names;
  std::sort(sorted.begin(), sorted.end());
  std::string text = std::string(kFirstLine) + "\n" + kListLine + "\n";
  for (const std::string& n : sorted) text += n + "\n";
  return text;
}

Marker ParseMarker(const std::string& text) {
  Marker m;
  if (text == std::string(kFirstLine) + "\n") {
    m.kind = Marker::Kind::kLegacy;
    return m;
  }
  const std::string head = std::string(kFirstLine) + "\n" + kListLine + "\n";
  if (text.compare(0, head.size(), head) != 0 || text.back() != '\n') return m;
  std::istringstream rest(text.substr(head.size()));
  for (std::string line; std::getline(rest, line);) {
    if (line.empty() || line.find('/') != std::string::npos || line == kReportMarker) return Marker{};
    m.files.insert(line);
  }
  m.kind = Marker::Kind::kListed;
  return m;
}

}  // namespace smc::report
