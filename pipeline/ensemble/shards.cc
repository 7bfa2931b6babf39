#include "pipeline/ensemble/shards.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "pipeline/ensemble/member_json.h"
#include "pipeline/ensemble/member_stream.h"
#include "pipeline/simulate/integrator.h"

namespace smc::ensemble {
namespace {

using nlohmann::json;

json HeaderJson(const MembersFileHeader& h) {
  return {{"ensemble_members_file", 1}, {"scenario", h.scenario}, {"fingerprint", h.fingerprint},
          {"seed", h.seed}, {"members", h.members}, {"shard", h.shard}, {"shards", h.shards}};
}

MembersFileHeader HeaderFromJson(const json& j, const std::string& path) {
  if (!j.is_object() || !j.contains("ensemble_members_file"))
    throw std::invalid_argument(path + ":1: not an ensemble members file (no header line)");
  MembersFileHeader h;
  h.scenario = j.at("scenario").get<std::string>();
  h.fingerprint = j.at("fingerprint").get<std::string>();
  h.seed = j.at("seed").get<std::uint64_t>();
  h.members = j.at("members").get<std::uint64_t>();
  h.shard = j.at("shard").get<std::uint64_t>();
  h.shards = j.at("shards").get<std::uint64_t>();
  return h;
}

bool SameRun(const MembersFileHeader& a, const MembersFileHeader& b) {
  return a.scenario == b.scenario && a.fingerprint == b.fingerprint && a.seed == b.seed &&
         a.members == b.members;
}

}  // namespace

ShardRange ShardMembers(std::uint64_t members, std::uint64_t shard, std::uint64_t shards) {
  // 128-bit products keep floor(i N / n) exact for any N, n below 2^64.
  const auto bound = [&](std::uint64_t i) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(i) * members) / shards);
  };
  return {bound(shard), bound(shard + 1)};
}

void ParseShard(const std::string& text, std::uint64_t* shard, std::uint64_t* shards) {
  unsigned long long i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%llu/%llu%c", &i, &n, &tail) != 2 || n == 0 || i >= n ||
      text.find('-') != std::string::npos)
    throw std::invalid_argument("--shard '" + text + "': expected i/n with 0 <= i < n, e.g. 0/3");
  *shard = i;
  *shards = n;
}

std::string Fingerprint(const std::string& text) {
  std::uint64_t h = 0;
  for (unsigned char c : text) h = SplitMix64(h ^ c);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

MembersFile ReadMembersFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  MembersFile f;
  if (lines.empty()) throw std::invalid_argument(path + ":1: empty members file");
  try {
    f.header = HeaderFromJson(json::parse(lines[0]), path);
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ":1: bad header: " + e.what());
  }
  for (std::size_t i = 1; i < lines.size(); ++i) {
    try {
      f.members.push_back(MemberFromJson(json::parse(lines[i])));
    } catch (const std::exception& e) {
      if (i + 1 == lines.size()) {  // torn by a kill during the write: that member reruns
        f.torn_last_line = true;
        break;
      }
      throw std::invalid_argument(path + ":" + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return f;
}

bool MemberFailed(const MemberResult& m) {
  const std::string collapse = sim::ToString(sim::RunStatus::kStepSizeCollapse);
  const std::string max_steps = sim::ToString(sim::RunStatus::kMaxStepsExceeded);
  for (const auto& row : m.records)
    for (const Record& r : row)
      if (r.metrics.status == collapse || r.metrics.status == max_steps) return true;
  return false;
}

MembersWriter::MembersWriter(const std::string& path, const MembersFileHeader& header,
                             bool rerun_failed, std::vector<MemberResult>* done) {
  done->clear();
  if (std::filesystem::exists(path)) {
    resumed_ = true;
    const MembersFile f = ReadMembersFile(path);
    if (!SameRun(f.header, header) || f.header.shard != header.shard ||
        f.header.shards != header.shards)
      throw std::invalid_argument(path + ": holds members of another run (scenario '" +
                                  f.header.scenario + "', shard " + std::to_string(f.header.shard) +
                                  "/" + std::to_string(f.header.shards) + ", fingerprint " +
                                  f.header.fingerprint + "); remove it or choose another file");
    // Rewrite without a torn last line (and without failed members when asked).
    std::string text = HeaderJson(header).dump() + "\n";
    for (const MemberResult& m : f.members) {
      if (rerun_failed && MemberFailed(m)) {
        ++rerun_;
        continue;
      }
      text += ToJson(m).dump() + "\n";
      done->push_back(m);
    }
    const std::string tmp = path + ".tmp";
    std::ofstream(tmp, std::ios::trunc) << text;
    std::filesystem::rename(tmp, path);
    out_.open(path, std::ios::app);
  } else {
    if (const auto dir = std::filesystem::path(path).parent_path(); !dir.empty())
      std::filesystem::create_directories(dir);
    out_.open(path, std::ios::trunc);
    out_ << HeaderJson(header).dump() << "\n";
    out_.flush();
  }
  if (!out_) throw std::invalid_argument(path + ": cannot be written");
}

void MembersWriter::Append(const MemberResult& m) {
  const std::string line = ToJson(m).dump() + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  out_ << line;
  out_.flush();
}

std::vector<MemberResult> MergeMembers(const std::vector<MembersFile>& files) {
  if (files.empty()) throw std::invalid_argument("merge: no members files given");
  const MembersFileHeader& h = files[0].header;
  std::map<std::uint64_t, MemberResult> by_index;
  for (const MembersFile& f : files) {
    if (!SameRun(f.header, h))
      throw std::invalid_argument("merge: shard " + std::to_string(f.header.shard) +
                                  " belongs to another run (scenario '" + f.header.scenario +
                                  "', fingerprint " + f.header.fingerprint + " vs " +
                                  h.fingerprint + ")");
    for (const MemberResult& m : f.members) {
      auto [it, inserted] = by_index.emplace(m.member, m);
      if (!inserted && ToJson(it->second).dump() != ToJson(m).dump())
        throw std::invalid_argument("merge: member " + std::to_string(m.member) +
                                    " appears twice with different numbers");
    }
  }
  std::vector<MemberResult> out;
  for (std::uint64_t i = 0; i < h.members; ++i) {
    auto it = by_index.find(i);
    if (it == by_index.end())
      throw std::invalid_argument("merge: member " + std::to_string(i) + " of " +
                                  std::to_string(h.members) + " is in none of the files");
    out.push_back(std::move(it->second));
  }
  if (by_index.size() > h.members)
    throw std::invalid_argument("merge: members beyond the ensemble's " + std::to_string(h.members));
  return out;
}

}  // namespace smc::ensemble
