#include "core/common/types.h"

namespace inhand {
namespace {

constexpr std::array<std::string_view, 4> kPrimitiveNames = {"none", "position", "composite",
                                                             "hybrid"};

}  // namespace

Vec3 RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d RotationFromVector(const Vec3& r) {
  const double a = r.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, r / a).toRotationMatrix();
}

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
