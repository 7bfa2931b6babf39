#include "fuzz/fuzz_targets.h"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "models/model_loader.h"
#include "pipeline/common/input_error.h"
#include "pipeline/diff/report_diff.h"
#include "pipeline/ensemble/shards.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/scenario/scenario.h"

namespace smc::fuzz {
namespace {
namespace fs = std::filesystem;

// scratch/ with models, reference and the shipped scenarios linked in; made once.
const fs::path& Scratch() {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("smc_fuzz_" + std::to_string(getpid()));
    const fs::path source = SMC_SOURCE_ROOT;
    fs::remove_all(r);
    fs::create_directories(r / "scenarios");
    fs::create_directory_symlink(source / "models", r / "models");
    fs::create_directory_symlink(source / "reference", r / "reference");
    for (const auto& e : fs::directory_iterator(source / "scenarios"))
      if (e.path().extension() == ".yaml")
        fs::create_symlink(e.path(), r / "scenarios" / e.path().filename());
    return r;
  }();
  return root;
}

std::string WriteInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path p = Scratch() / "scenarios" / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

void WriteBytes(const fs::path& p, const char* data, std::size_t size) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(data, static_cast<std::streamsize>(size));
}

// The header of the seed corpus's members files (fuzz/corpus/shard, checkpoint: written by
// fuzz/make_seed_corpus.py's members files, a scenario of 2 cases x 2 designs, 4 members).
ensemble::MembersFileHeader CorpusHeader(std::uint64_t shard, std::uint64_t shards) {
  ensemble::MembersFileHeader h;
  h.scenario = "fuzz";
  h.fingerprint = ensemble::Fingerprint("fuzz");
  h.seed = 1;
  h.members = 4;
  h.shard = shard;
  h.shards = shards;
  h.cases = 2;
  h.designs = 2;
  return h;
}

}  // namespace

void ReadShardBytes(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ensemble::MembersFile f = ensemble::ParseMembersFile("shard.jsonl", text);
    ensemble::MergeMembers({"shard.jsonl"}, {f}, CorpusHeader(0, 1));
  } catch (const InputError&) {
  }
}

void ResumeCheckpointBytes(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = Scratch() / "checkpoint";
  fs::remove_all(dir);
  const fs::path p = dir / "ck.jsonl";
  WriteBytes(p, reinterpret_cast<const char*>(data), size);
  try {
    std::vector<ensemble::MemberResult> done;
    ensemble::MembersWriter w(p.string(), CorpusHeader(0, 1), /*rerun_failed=*/true, &done);
    ensemble::MemberResult m;
    m.member = 3;
    m.factors.resize(2);
    m.records.assign(2, std::vector<ensemble::Record>(2));
    w.Append(m);
    w.Close();
    ensemble::ReadMembersFile(p.string());  // what it wrote reads back
  } catch (const InputError&) {
  } catch (const report::OutputRefused&) {
  }
}

void DiffResultJsonBytes(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const char* cut = static_cast<const char*>(std::memchr(text, 0xff, size));
  const fs::path dir = Scratch() / "diff";
  fs::remove_all(dir);
  WriteBytes(dir / "old/t/result.json", text, cut ? static_cast<std::size_t>(cut - text) : size);
  if (cut) WriteBytes(dir / "new/t/result.json", cut + 1, size - static_cast<std::size_t>(cut - text) - 1);
  else WriteBytes(dir / "new/t/result.json", text, size);
  try {
    diff::FormatDiff(diff::DiffTrees((dir / "old").string(), (dir / "new").string()));
  } catch (const InputError&) {
  }
}

void LoadScenarioBytes(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteInput("fuzz_input.yaml", data, size);
  try {
    scenario::LoadScenario(path);
  } catch (const InputError&) {
  }
}

void LoadModelBytes(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteInput("fuzz_model.yaml", data, size);
  try {
    LoadModel(path);
  } catch (const InputError&) {
  }
}

}  // namespace smc::fuzz
