#include "core/sim/scene_builder.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/common/markup.h"

namespace inhand::sim {
namespace {

struct Xml {
  std::ostringstream os;
  int depth = 0;
  Xml() { os << std::setprecision(17); }
  std::ostream& Line() { return os << std::string(2 * depth, ' '); }
};

// a string as the text of an XML attribute value: names from the scenario and the URDF never
// change the structure of the scene
std::string Esc(const std::string& text) { return EscapeMarkup(text); }

// a string inside an XML comment: "--" may not appear there
std::string CommentText(const std::string& text) {
  std::string out;
  for (char c : Esc(text)) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  return out;
}

std::string V(double a, double b, double c) {
  std::ostringstream os;
  os << std::setprecision(17) << a << " " << b << " " << c;
  return os.str();
}
std::string V(const urdf::Vector3& v) { return V(v.x, v.y, v.z); }
std::string V(const Vec3& v) { return V(v.x(), v.y(), v.z()); }
std::string Q(const urdf::Rotation& r) {
  std::ostringstream os;
  os << std::setprecision(17) << r.w << " " << r.x << " " << r.y << " " << r.z;
  return os.str();
}
std::string Q(const Quat& q) {
  std::ostringstream os;
  os << std::setprecision(17) << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return os.str();
}

// the role colours of the fingers are set at render time; here every link is grey
void EmitGeoms(Xml& x, const urdf::Link& link, const scenario::Scenario& s) {
  const scenario::HandSpec& hand = s.hand;
  for (const auto& c : link.collision_array) {
    if (!c || !c->geometry) continue;
    const bool pad = c->name.size() > 4 && c->name.compare(c->name.size() - 4, 4, "_pad") == 0;
    auto& l = x.Line() << "<geom name=\"" << Esc(c->name) << "\" pos=\"" << V(c->origin.position)
                       << "\" quat=\"" << Q(c->origin.rotation) << "\"";
    switch (c->geometry->type) {
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
        l << " type=\"sphere\" size=\"" << s.radius << "\"";
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& s = static_cast<const urdf::Cylinder&>(*c->geometry);
        l << " type=\"cylinder\" size=\"" << s.radius << " " << s.length / 2 << "\"";
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& s = static_cast<const urdf::Box&>(*c->geometry);
        l << " type=\"box\" size=\"" << V(s.dim.x / 2, s.dim.y / 2, s.dim.z / 2) << "\"";
        break;
      }
      default:
        throw std::runtime_error("link '" + link.name + "': collision '" + c->name +
                                 "' uses a mesh; only sphere, cylinder and box are supported");
    }
    l << " class=\"" << (pad ? "pad" : "hand") << "\"";
    if (pad)
      l << " condim=\"" << hand.pad_condim << "\" friction=\"" << hand.friction << " "
        << s.PadTorsionalFriction() << " 0.0001\"";
    l << "/>\n";
  }
}

void EmitInertial(Xml& x, const urdf::Link& link) {
  if (!link.inertial || link.inertial->mass <= 0) return;
  const auto& in = *link.inertial;
  // URDF's tensor is in the inertial origin frame; MJCF's fullinertia is in the body frame
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const auto& r = in.origin.rotation;
  const Eigen::Matrix3d rot = Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  const Eigen::Matrix3d b = rot * i * rot.transpose();
  x.Line() << "<inertial pos=\"" << V(in.origin.position) << "\" mass=\"" << in.mass
           << "\" fullinertia=\"" << b(0, 0) << " " << b(1, 1) << " " << b(2, 2) << " " << b(0, 1)
           << " " << b(0, 2) << " " << b(1, 2) << "\"/>\n";
}

void EmitBody(Xml& x, const urdf::Link& link, const urdf::Joint* parent_joint,
              const scenario::Scenario& s) {
  const scenario::HandSpec& hand = s.hand;
  if (parent_joint) {
    const auto& o = parent_joint->parent_to_joint_origin_transform;
    x.Line() << "<body name=\"" << Esc(link.name) << "\" pos=\"" << V(o.position) << "\" quat=\""
             << Q(o.rotation) << "\">\n";
  } else {
    x.Line() << "<body name=\"" << Esc(link.name) << "\" pos=\"0 0 0\">\n";
  }
  ++x.depth;
  EmitInertial(x, link);
  if (parent_joint && parent_joint->type != urdf::Joint::FIXED) {
    if (parent_joint->type != urdf::Joint::REVOLUTE)
      throw std::runtime_error("joint '" + parent_joint->name + "': only revolute and fixed");
    if (!parent_joint->limits)
      throw std::runtime_error("joint '" + parent_joint->name + "' has no limits");
    x.Line() << "<joint name=\"" << Esc(parent_joint->name) << "\" type=\"hinge\" axis=\""
             << V(parent_joint->axis) << "\" limited=\"true\" range=\""
             << parent_joint->limits->lower << " " << parent_joint->limits->upper << "\" damping=\""
             << hand.damping << "\" armature=\"" << hand.armature << "\"/>\n";
  }
  EmitGeoms(x, link, s);
  if (link.name.size() > 4 && link.name.compare(link.name.size() - 4, 4, "_tip") == 0)
    x.Line() << "<site name=\"" << Esc(link.name) << "\" size=\"0.004\" rgba=\"1 0.3 0.3 1\"/>\n";
  for (const auto& j : link.child_joints) {
    for (const auto& child : link.child_links) {
      if (child->name == j->child_link_name) EmitBody(x, *child, j.get(), s);
    }
  }
  --x.depth;
  x.Line() << "</body>\n";
}

// a camera at `pos` looking at `lookat`, z up: MJCF xyaxes (x right, y up in the image)
std::string XyAxes(const Vec3& pos, const Vec3& lookat) {
  const Vec3 fwd = (lookat - pos).normalized();
  Vec3 right = fwd.cross(Vec3::UnitZ());
  if (right.norm() < 1e-6) right = Vec3::UnitX();
  right.normalize();
  const Vec3 up = right.cross(fwd);
  std::ostringstream os;
  os << std::setprecision(17) << right.x() << " " << right.y() << " " << right.z() << " " << up.x()
     << " " << up.y() << " " << up.z();
  return os.str();
}

// a box with rounded edges and corners (the sphere-swept box of half extents size, radius
// edge_radius): MuJoCo collides a mesh by its convex hull, so points on the eight corner
// spheres are enough; the hull's flat faces and cylindrical edges come from them
void EmitRoundedBoxMesh(Xml& x, const scenario::ObjectSpec& o) {
  const double r = o.edge_radius;
  const Vec3 core = o.size() - Vec3::Constant(r);
  constexpr int kLat = 4, kLon = 8;  // per corner octant
  auto& l = x.Line() << "  <mesh name=\"" << SceneNames::kObjectGeom << "\" vertex=\"";
  for (int c = 0; c < 8; ++c) {
    const Vec3 sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
    for (int i = 0; i <= kLat; ++i) {
      const double polar = 0.5 * M_PI * i / kLat;  // from the z pole to the equator
      for (int j = 0; j <= (i == 0 ? 0 : kLon); ++j) {
        const double az = 0.5 * M_PI * j / kLon;
        const Vec3 n(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az),
                     std::cos(polar));
        l << V(sign.cwiseProduct(core + r * n)) << " ";
      }
    }
  }
  l << "\"/>\n";
}

void EmitObject(Xml& x, const scenario::ObjectSpec& o) {
  const Quat q = Eigen::AngleAxisd(o.rpy.z(), Vec3::UnitZ()) *
                 Eigen::AngleAxisd(o.rpy.y(), Vec3::UnitY()) *
                 Eigen::AngleAxisd(o.rpy.x(), Vec3::UnitX());
  x.Line() << "<body name=\"" << SceneNames::kObjectBody << "\" pos=\"" << V(o.position)
           << "\" quat=\"" << Q(q) << "\">\n";
  ++x.depth;
  x.Line() << "<freejoint name=\"object\"/>\n";
  auto& l = x.Line() << "<geom name=\"" << SceneNames::kObjectGeom << "\" class=\"object\" type=\""
                     << (o.shape == "rounded_box" ? "mesh" : Esc(o.shape))
                     << "\" material=\"object\" size=\"";
  if (o.shape == "rounded_box") {
    l << V(o.size()) << "\" mesh=\"" << SceneNames::kObjectGeom;
  } else if (o.shape == "sphere") {
    l << o.size().x();
  } else if (o.shape == "cylinder" || o.shape == "capsule") {
    l << o.size().x() << " " << o.size().y();
  } else {
    l << V(o.size());
  }
  l << "\" mass=\"" << o.mass << "\" friction=\"" << V(o.friction) << "\"/>\n";
  x.Line() << "<site name=\"object_frame\" size=\"0.003\" rgba=\"0 0 0 0\"/>\n";
  --x.depth;
  x.Line() << "</body>\n";
}

}  // namespace

std::string BuildSceneXml(const scenario::Scenario& s) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(s.hand.urdf);
  if (!urdf) throw std::runtime_error(s.hand.urdf + ": not a valid URDF");
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root || root->name != SceneNames::kPalmBody)
    throw std::runtime_error(s.hand.urdf + ": the root link must be 'palm'");
  for (Finger f : kAllFingers) {
    if (!urdf->getLink(SceneNames::TipBody(f)))
      throw std::runtime_error(s.hand.urdf + ": no link '" + SceneNames::TipBody(f) + "'");
    for (int j = 0; j < kJointsPerFinger; ++j)
      if (!urdf->getJoint(SceneNames::Joint(f, j)))
        throw std::runtime_error(s.hand.urdf + ": no joint '" + SceneNames::Joint(f, j) + "'");
  }

  const auto& p = s.physics;
  Xml x;
  x.Line() << "<mujoco model=\"inhand_" << Esc(s.name) << "\">\n";
  ++x.depth;
  x.Line() << "<!-- composed by inhand from " << CommentText(s.hand.urdf) << " and "
           << CommentText(s.file) << " -->\n";
  x.Line() << "<compiler angle=\"radian\" autolimits=\"true\" boundmass=\"1e-6\" "
              "boundinertia=\"1e-10\"/>\n";
  x.Line() << "<option timestep=\"" << p.timestep << "\" integrator=\""
           << (p.integrator == "euler" ? "Euler"
               : p.integrator == "rk4" ? "RK4"
                                       : "implicit")
           << "\" cone=\"" << p.cone << "\" impratio=\"" << p.impratio << "\" iterations=\""
           << p.iterations << "\" noslip_iterations=\"" << p.noslip_iterations << "\" gravity=\""
           << V(p.gravity) << "\"/>\n";
  x.Line() << "<size njmax=\"" << p.njmax << "\" nconmax=\"" << p.nconmax << "\"/>\n";
  x.Line() << "<visual><global offwidth=\"" << std::max(s.outputs.width, 640) << "\" offheight=\""
           << std::max(s.outputs.height, 480)
           << "\"/><quality shadowsize=\"2048\"/><map znear=\"0.01\"/></visual>\n";
  x.Line() << "<default>\n";
  ++x.depth;
  x.Line() << "<default class=\"hand\"><geom contype=\"1\" conaffinity=\"0\" condim=\"3\" "
              "rgba=\"0.55 0.57 0.6 1\" solref=\""
           << s.hand.link_timeconst << " 1\" friction=\"" << s.hand.link_friction
           << " 0.005 0.0001\"/></default>\n";
  x.Line() << "<default class=\"pad\"><geom contype=\"1\" conaffinity=\"0\" condim=\"4\" "
              "rgba=\"0.25 0.27 0.3 1\" solref=\""
           << s.hand.pad_timeconst << " 1\" solimp=\"" << V(s.hand.pad_solimp)
           << "\"/></default>\n";
  x.Line() << "<default class=\"object\"><geom contype=\"2\" conaffinity=\"1\" condim=\"3\" "
              "rgba=\"1 1 1 1\" solref=\""
           << s.object.timeconst << " 1\"/></default>\n";
  --x.depth;
  x.Line() << "</default>\n";
  x.Line() << "<asset>\n";
  x.Line() << "  <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.92 0.92 0.92\" "
              "rgb2=\"0.82 0.82 0.82\" width=\"256\" height=\"256\"/>\n";
  x.Line()
      << "  <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.62 0.66 0.72\" "
         "rgb2=\"0.2 0.22 0.26\" width=\"64\" height=\"64\"/>\n";
  x.Line() << "  <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0\"/>\n";
  // a high-contrast checker (cream and navy, neither a role colour nor the force magenta)
  // makes the object's rotation visible in a 640x480 video
  x.Line()
      << "  <texture name=\"object\" type=\"cube\" builtin=\"checker\" rgb1=\"0.95 0.93 0.85\" "
         "rgb2=\"0.1 0.14 0.4\" width=\"64\" height=\"64\"/>\n";
  x.Line() << "  <material name=\"object\" texture=\"object\" texuniform=\"false\"/>\n";
  if (s.object.shape == "rounded_box") EmitRoundedBoxMesh(x, s.object);
  x.Line() << "</asset>\n";
  x.Line() << "<worldbody>\n";
  ++x.depth;
  x.Line() << "<light name=\"key\" pos=\"0.4 0.3 0.6\" dir=\"-0.5 -0.35 -0.8\" diffuse=\"0.7 0.7 "
              "0.7\" castshadow=\"true\"/>\n";
  x.Line() << "<light name=\"fill\" pos=\"-0.3 -0.3 0.4\" dir=\"0.4 0.4 -0.6\" diffuse=\"0.35 "
              "0.35 0.35\" castshadow=\"false\"/>\n";
  x.Line() << "<geom name=\"floor\" type=\"plane\" pos=\"0 0 -0.16\" size=\"0.6 0.6 0.01\" "
              "material=\"grid\" contype=\"0\" conaffinity=\"2\"/>\n";
  for (const auto& c : s.cameras)
    x.Line() << "<camera name=\"" << Esc(c.name) << "\" pos=\"" << V(c.position) << "\" xyaxes=\""
             << XyAxes(c.position, c.lookat) << "\" fovy=\"" << c.fovy << "\"/>\n";
  EmitBody(x, *root, nullptr, s);
  EmitObject(x, s.object);
  --x.depth;
  x.Line() << "</worldbody>\n";
  x.Line() << "<equality><weld name=\"" << SceneNames::kHumanWeld << "\" body1=\""
           << SceneNames::kObjectBody << "\" solref=\"" << s.object.human.weld_timeconst
           << " 1\"/></equality>\n";
  x.Line() << "<actuator>\n";
  for (Finger f : kAllFingers) {
    for (int j = 0; j < kJointsPerFinger; ++j) {
      const auto joint = urdf->getJoint(SceneNames::Joint(f, j));
      x.Line() << "  <position name=\"" << Esc(joint->name) << "\" joint=\"" << Esc(joint->name)
               << "\" kp=\"" << s.hand.kp << "\" ctrlrange=\"" << joint->limits->lower << " "
               << joint->limits->upper << "\" forcerange=\"" << -joint->limits->effort << " "
               << joint->limits->effort << "\"/>\n";
    }
  }
  x.Line() << "</actuator>\n";
  --x.depth;
  x.Line() << "</mujoco>\n";
  return x.os.str();
}

}  // namespace inhand::sim
