// What the renderer draws on top of the simulated scene: contact forces, finger colours by
// role, finger labels, the target object frame beside the actual one, and HUD text. Plain
// data, no GL.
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

struct OverlayLabel {
  Vec3 position = Vec3::Zero();  // world [m]
  std::string text;
};

// The contact markers, force arrows and labels are drawn after the scene, on top of it, so a
// force that points into the object stays visible; the frames are scene geoms (depth-tested).
struct Overlay {
  // a dot at the point and an arrow from it along the force on the object
  std::vector<OverlayContact> contacts;
  // the controller's desired normal forces, one per gripping finger at its pad's contact point:
  // ghost arrows (outlines, the same scale) over the true ones, drawn if `desired_arrows`
  std::vector<OverlayContact> desired;
  std::vector<GeomColor> geom_colors;  // e.g. fingertips coloured by role
  std::vector<OverlayLabel> labels;    // e.g. T, F, M, R beside the fingertips
  OverlayFrame object;                 // actual object frame: solid axis arrows
  OverlayFrame target;                 // target frame O': pale axis arrows
  std::vector<std::string> hud;        // lines at the top left (time, task state)

  bool force_arrows = true;  // the viewer's toggles
  bool contact_points = true;
  bool desired_arrows = false;
  double force_scale = 0.02;        // arrow length per newton [m/N]
  double min_arrow_length = 0.012;  // shortest arrow drawn for a non-zero force [m]
  double frame_length = 0.06;       // axis arrow length [m]
};

// the colours the pictures use, in one place (the viewer's legend and the tests read them)
namespace overlay_colors {
inline constexpr std::array<float, 4> kForce{0.95f, 0.1f, 0.85f, 1.f};   // magenta
inline constexpr std::array<float, 4> kContact{1.0f, 0.9f, 0.1f, 1.f};   // yellow
inline constexpr std::array<float, 4> kDesired{0.f, 0.95f, 0.95f, 1.f};  // cyan (ghost outline)
inline constexpr std::array<float, 4> kGrip{0.15f, 0.45f, 0.85f, 1.f};   // blue
inline constexpr std::array<float, 4> kExplore{0.95f, 0.6f, 0.1f, 1.f};  // orange
inline constexpr std::array<float, 4> kFree{0.35f, 0.37f, 0.4f, 1.f};    // grey
}  // namespace overlay_colors

}  // namespace inhand
