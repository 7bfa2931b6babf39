#include "fuzz/fuzz_targets.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "models/model_loader.h"
#include "pipeline/common/input_error.h"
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

}  // namespace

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
