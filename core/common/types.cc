#include "core/common/types.h"

namespace inhand {
namespace {

constexpr std::array<std::string_view, 4> kPrimitiveNames = {"none", "position", "composite",
                                                             "hybrid"};

}  // namespace

bool FingerFromLetter(char c, Finger* out) {
  for (Finger f : kAllFingers) {
    if (Letter(f) == c) {
      *out = f;
      return true;
    }
  }
  return false;
}

std::string_view RoleName(FingerRole r) {
  switch (r) {
    case FingerRole::kFree:
      return "free";
    case FingerRole::kGrip:
      return "grip";
    case FingerRole::kExplore:
      return "explore";
  }
  return "?";
}

std::string_view ToString(PrimitiveKind k) { return NameOfCode(kPrimitiveNames, Code(k)); }

std::string_view PrimitiveName(int code) { return NameOfCode(kPrimitiveNames, code); }

bool PrimitiveFromName(std::string_view name, PrimitiveKind* out) {
  for (size_t i = 0; i < kPrimitiveNames.size(); ++i) {
    if (kPrimitiveNames[i] == name) {
      *out = static_cast<PrimitiveKind>(i);
      return true;
    }
  }
  return false;
}

}  // namespace inhand
