// Composes the MuJoCo scene of a scenario as MJCF text: the hand from its URDF (the single
// source of truth for kinematics; URDF carries no actuators, sites or contact settings, so they
// are added here), position servos per joint, a tactile site per fingertip, the object as a
// free body, the human's weld, lights, cameras and a floor.
#pragma once

#include <string>

#include "core/scenario/scenario.h"

namespace inhand::sim {

// names the simulation uses to find things in the composed scene
struct SceneNames {
  static std::string TipBody(Finger f) { return std::string(1, Letter(f)) + "_tip"; }
  static std::string TipPad(Finger f) { return TipBody(f) + "_pad"; }
  static std::string Joint(Finger f, int j) {
    return std::string(1, Letter(f)) + "_j" + std::to_string(j);
  }
  static constexpr const char* kObjectBody = "object";
  static constexpr const char* kObjectGeom = "object_geom";
  static constexpr const char* kHumanWeld = "human";
  static constexpr const char* kPalmBody = "palm";
};

// throws std::runtime_error (file and reason) if the URDF cannot be read or lacks the hand's
// links and joints
std::string BuildSceneXml(const scenario::Scenario& s);

}  // namespace inhand::sim
