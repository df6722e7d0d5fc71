#include "core/task/phases.h"

#include <array>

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

}  // namespace inhand
