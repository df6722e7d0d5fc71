#include "tests/fuzz/scenario_target.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/model/hand_model.h"
#include "core/scenario/controller_yaml.h"
#include "core/scenario/scenario.h"
#include "core/sim/scene_builder.h"

namespace inhand::fuzz {
namespace fs = std::filesystem;
namespace {

// <tmp>/common -> scenarios/common, <tmp>/paper/*.yaml -> scenarios/paper/*.yaml, and the input
// as <tmp>/paper/input.yaml: "include: ../common/hand.yaml" resolves as it does in the repository
struct Scratch {
  fs::path dir, input, resolved;
  Scratch() {
    std::string tmpl = (fs::temp_directory_path() / "inhand_fuzz_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    dir = tmpl;
    const fs::path scenarios = fs::path(INHAND_SOURCE_DIR) / "scenarios";
    fs::create_directory_symlink(scenarios / "common", dir / "common");
    fs::create_directories(dir / "paper");
    for (const auto& e : fs::directory_iterator(scenarios / "paper"))
      fs::create_symlink(e.path(), dir / "paper" / e.path().filename());
    input = dir / "paper" / "input.yaml";
    resolved = dir / "resolved.yaml";
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

void Write(const fs::path& p, const char* data, size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  if (!out) std::abort();
}

// the resolved scenario without its first line (a comment naming the file it came from)
std::string Body(const std::string& resolved) { return resolved.substr(resolved.find('\n') + 1); }

// the hand model of a URDF, parsed once per path (the loader has checked the file already)
const HandModel& Hand(const std::string& urdf) {
  static std::map<std::string, HandModel> cache;
  auto it = cache.find(urdf);
  if (it == cache.end()) it = cache.emplace(urdf, HandModel::FromUrdfFile(urdf)).first;
  return it->second;
}

[[noreturn]] void Broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

int ScenarioOne(const uint8_t* data, size_t size) {
  static Scratch scratch;
  Write(scratch.input, reinterpret_cast<const char*>(data), size);
  scenario::Scenario s;
  try {
    s = scenario::LoadScenario(scratch.input.string());
    scenario::BuildController(s.controller, Hand(s.hand.urdf));
  } catch (const scenario::ScenarioError& e) {
    const std::string what = e.what();
    if (what.empty() || e.message().empty()) Broken("an error without a message", what);
    return 0;
  }
  sim::BuildSceneXml(s);
  const std::string resolved = s.ResolvedYaml();
  Write(scratch.resolved, resolved.data(), resolved.size());
  try {
    const scenario::Scenario back = scenario::LoadScenario(scratch.resolved.string());
    scenario::BuildController(back.controller, Hand(back.hand.urdf));
    if (Body(back.ResolvedYaml()) != Body(resolved))
      Broken("the resolved scenario does not load back to itself", resolved);
  } catch (const scenario::ScenarioError& e) {
    Broken("the resolved scenario of a good input is refused",
           std::string(e.what()) + "\n" + resolved);
  }
  return 0;
}

}  // namespace inhand::fuzz
