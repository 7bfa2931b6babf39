#pragma once
// The fuzz targets (the scenario and model loaders, and the readers of what the tool reads
// back: members files as shards and as checkpoints, and result.json in `diff`) as plain
// functions, shared by the
// libFuzzer harnesses (fuzz/*_fuzzer.cc, `make fuzz`) and the corpus replay test of the
// normal build (tests/fuzz/, run by `make test`).
//
// Each writes the input bytes to a scratch file and loads it. A loader may accept the
// input or refuse it with an InputError; anything else (another exception, a crash, a
// sanitizer report) is a bug: the function lets the exception escape.
//
// The scratch folder mirrors the repository layout (scratch/scenarios/input.yaml with
// scratch/models, scratch/reference and every shipped scenario linked beside it), so an
// input's `model: ../models/suboff_6kt.yaml` or `sources: [table15.yaml]` resolves.
#include <cstddef>
#include <cstdint>

namespace smc::fuzz {

void LoadScenarioBytes(const std::uint8_t* data, std::size_t size);
void LoadModelBytes(const std::uint8_t* data, std::size_t size);
// A members file read as a shard by `merge` (ensemble/shards.h ParseMembersFile, then
// MergeMembers against the header of the corpus's scenario).
void ReadShardBytes(const std::uint8_t* data, std::size_t size);
// A members file resumed as a checkpoint (MembersWriter, --rerun-failed; the file is
// rewritten or cut in place, then one member appended): accepted, or refused with an
// InputError / OutputRefused.
void ResumeCheckpointBytes(const std::uint8_t* data, std::size_t size);
// Two result.json files (the input split at its first 0xff byte; without one, the input
// against itself) compared by `diff` (diff/report_diff.h DiffTrees).
void DiffResultJsonBytes(const std::uint8_t* data, std::size_t size);

}  // namespace smc::fuzz
