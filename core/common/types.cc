#include "core/common/types.h"

namespace inhand {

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

}  // namespace inhand
