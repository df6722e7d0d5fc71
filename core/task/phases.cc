#include "core/task/phases.h"

#include <array>

#include "core/task/regrasp_planner.h"

namespace inhand {
namespace {

constexpr std::array<std::string_view, 9> kPhaseNames = {
    "idle", "approach", "contact", "grasp", "release requested", "hold", "task", "end", "replan"};
constexpr std::array<std::string_view, 6> kStateNames = {"none", "S1", "S2", "S3", "S4", "S5"};
constexpr std::array<std::string_view, 5> kFaultNames = {"none", "grasp timeout", "release timeout",
                                                         "task timeout", "auto-replan timeout"};

}  // namespace

std::string_view ToString(TaskPhase p) { return NameOfCode(kPhaseNames, Code(p)); }
std::string_view ToString(RegraspState s) { return NameOfCode(kStateNames, Code(s)); }
std::string_view ToString(TaskFault f) { return NameOfCode(kFaultNames, Code(f)); }
std::string_view PhaseName(int code) { return NameOfCode(kPhaseNames, code); }
std::string_view StateName(int code) { return NameOfCode(kStateNames, code); }
std::string_view FaultName(int code) { return NameOfCode(kFaultNames, code); }

std::string_view ActionName(int code) {
  const auto& actions = RegraspActions();
  if (code == 0) return "none";
  return code > 0 && code <= static_cast<int>(actions.size()) ? actions[code - 1].name : "?";
}

std::string DescribeStatus(int phase, int fault, std::string_view task, int state, int action) {
  std::string s(PhaseName(phase));
  if (fault != 0) s += " (" + std::string(FaultName(fault)) + ")";
  if (!task.empty()) s += ": " + std::string(task);
  if (state > 0) {
    s += " [" + std::string(StateName(state));
    if (action > 0) s += ", " + std::string(ActionName(action));
    s += "]";
  }
  return s;
}

}  // namespace inhand
