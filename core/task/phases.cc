#include "core/task/phases.h"

#include <array>

namespace inhand {
namespace {

constexpr std::array<std::string_view, 9> kPhaseNames = {
    "idle", "approach", "contact", "grasp", "release requested", "hold", "task", "end", "replan"};
constexpr std::array<std::string_view, 4> kPrimitiveNames = {"none", "position", "composite",
                                                             "hybrid"};
constexpr std::array<std::string_view, 5> kFaultNames = {"none", "grasp timeout", "release timeout",
                                                         "task timeout", "auto-replan timeout"};

}  // namespace

std::string_view FaultName(int fault) {
  return fault >= 0 && fault < static_cast<int>(kFaultNames.size()) ? kFaultNames[fault] : "?";
}

std::string_view PhaseName(int phase) {
  return phase >= 0 && phase < static_cast<int>(kPhaseNames.size()) ? kPhaseNames[phase] : "?";
}

std::string_view PrimitiveName(int primitive) {
  return primitive >= 0 && primitive < static_cast<int>(kPrimitiveNames.size())
             ? kPrimitiveNames[primitive]
             : "?";
}

bool PrimitiveFromName(std::string_view name, int* out) {
  for (size_t i = 0; i < kPrimitiveNames.size(); ++i) {
    if (kPrimitiveNames[i] == name) {
      *out = static_cast<int>(i);
      return true;
    }
  }
  return false;
}

}  // namespace inhand
