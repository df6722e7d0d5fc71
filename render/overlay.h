// What the renderer draws on top of the simulated scene: contact forces, finger colours by
// role, the target object frame beside the actual one, and HUD text. Plain data, no GL.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/common/types.h"

namespace inhand {

struct OverlayContact {
  Vec3 position = Vec3::Zero();  // world [m]
  Vec3 force = Vec3::Zero();     // force on the object, world [N]
};

struct GeomColor {
  int geom = -1;  // model geom id
  std::array<float, 4> rgba{1.f, 1.f, 1.f, 1.f};
};

struct OverlayFrame {
  bool valid = false;
  Vec3 position = Vec3::Zero();         // world [m]
  Quat orientation = Quat::Identity();  // world
};

struct Overlay {
  std::vector<OverlayContact> contacts;  // sphere at the point, force arrow ending there
  std::vector<GeomColor> geom_colors;    // e.g. fingertips coloured by role
  OverlayFrame object;                   // actual object frame: solid axis arrows
  OverlayFrame target;                   // target frame O': pale axis arrows
  std::vector<std::string> hud;          // lines at the top left (time, task state)

  double force_scale = 0.01;   // arrow length per newton [m/N]
  double frame_length = 0.06;  // axis arrow length [m]
};

}  // namespace inhand
