#include "export/mjcf_export.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "export/tricycle_bodies.hpp"
#include "export/xml_text.hpp"

namespace trike {
namespace {

using xml::attr;
using xml::num;
using xml::vec;

// Collision bits: a robot geom and a world geom touch when the world geom's
// contype meets the robot geom's conaffinity; robot geoms have contype 0 and
// world geoms conaffinity 0, so neither touches its own kind.
constexpr int kGroundBit = 1;
constexpr int kObstacleBit = 2;
constexpr int kWheelAffinity = kGroundBit | kObstacleBit;
constexpr int kFrameAffinity = kObstacleBit;

std::string inertial(const BodyInertia& b) {
  return "<inertial pos=\"0 0 0\"" + attr("mass", b.mass_kg) + attr("diaginertia", b.principal_kgm2) + "/>";
}

std::string wheel(const TricycleBodies& t, const WheelBody& w, const std::string& indent) {
  std::ostringstream o;
  o << indent << "<body" << attr("name", w.link_name) << attr("pos", w.joint_origin_m) << ">\n"
    << indent << "  <joint" << attr("name", w.joint_name) << " type=\"hinge\" axis=\"0 1 0\"/>\n"
    << indent << "  " << inertial(w.inertia) << "\n";
  if (t.wheel_collider == WheelShape::Sphere)
    o << indent << "  <geom" << attr("name", w.link_name + "_collider") << " class=\"wheel\" type=\"sphere\""
      << attr("size", num(w.radius_m)) << "/>\n";
  else
    o << indent << "  <geom" << attr("name", w.link_name + "_collider") << " class=\"wheel\" type=\"cylinder\""
      << attr("size", num(w.radius_m) + " " + num(0.5 * t.wheel_width_m)) << " zaxis=\"0 1 0\"/>\n";
  o << indent << "  <geom" << attr("name", w.link_name + "_visual") << " class=\"visual\" type=\"cylinder\""
    << attr("size", num(w.radius_m) + " " + num(0.5 * t.wheel_width_m)) << " zaxis=\"0 1 0\" rgba=\"0.1 0.1 0.1 1\"/>\n"
    << indent << "</body>\n";
  return o.str();
}

}  // namespace

std::string export_mjcf(const Scene& scene, const MjcfContact& contact) {
  const TricycleBodies t = tricycle_bodies(scene);
  const TricycleParams& p = scene.robot;
  const double h_step = scene.bullet.physics_step_s;
  const double heading_rad = scene.start_heading_deg * std::numbers::pi / 180.0;

  // Steering servo: the scene's law, or the ideal servo's stiff stand-in.
  double kp = scene.steering.stiffness_Nm_per_rad, damping = scene.steering.damping_Nms_per_rad(p.J_w1());
  std::string servo_note = "the scene's realistic servo: kp = k_s, joint damping b_s";
  if (scene.steering.mode == SteeringMode::Ideal) {
    const double omega = kIdealServoFrequencyTimesStep / h_step;
    kp = p.J_w1() * omega * omega;
    damping = 2.0 * p.J_w1() * omega;
    servo_note = "ideal steering: critically damped servo, natural frequency " + num(omega) +
                 " rad/s about J_w1; ramp ctrl to each command";
  }

  const std::string solref = num(contact.timeconst_in_steps * h_step) + " " + num(contact.dampratio);
  const std::string solimp =
      num(contact.solimp_dmin) + " " + num(contact.solimp_dmax) + " " + num(contact.solimp_width_m);

  std::ostringstream o;
  o << "<!-- trike's tricycle and scene \"" << xml::comment_safe(scene.name) << "\", exported by `trike export`.\n"
    << "     SI units, radians. Body frame: x forward, y toward rear wheel 2 (left), z up; the body \"frame\"\n"
    << "     has its origin at the frame's centre of mass, placed at the scene's start pose.\n"
    << "     Actuators: \"drive\" (ctrl = tau_1, N m, on front_axle); \"steering_servo\" (ctrl = delta_r, rad):\n"
    << "     " << xml::comment_safe(servo_note) << ".\n"
    << "     Contact (src/export/README.md): one sphere per wheel, condim " << contact.condim << ", "
    << contact.cone << " cone, impratio " << num(contact.impratio) << ",\n"
    << "     solref = (" << num(contact.timeconst_in_steps) << " steps, damping ratio " << num(contact.dampratio)
    << "), noslip_iterations " << contact.noslip_iterations << ". -->\n";
  o << "<mujoco" << attr("model", "trike") << ">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option" << attr("timestep", h_step) << attr("gravity", Eigen::Vector3d(0, 0, -kExportGravity_mps2))
    << attr("integrator", contact.integrator) << attr("cone", contact.cone) << attr("impratio", contact.impratio)
    << attr("iterations", num(contact.solver_iterations)) << attr("tolerance", contact.solver_tolerance)
    << attr("noslip_iterations", num(contact.noslip_iterations)) << "/>\n"
    << "  <default>\n"
    << "    <geom" << attr("condim", num(contact.condim)) << attr("friction", num(t.friction) + " 0 0")
    << attr("solref", solref) << attr("solimp", solimp) << "/>\n"
    << "    <default class=\"wheel\"><geom contype=\"0\"" << attr("conaffinity", num(kWheelAffinity))
    << " rgba=\"0.1 0.1 0.1 0.3\"/></default>\n"
    << "    <default class=\"visual\"><geom contype=\"0\" conaffinity=\"0\" group=\"1\"/></default>\n"
    << "    <joint damping=\"0\" armature=\"0\" frictionloss=\"0\" limited=\"false\"/>\n"
    << "  </default>\n";

  o << "  <worldbody>\n"
    << "    <light pos=\"0 0 10\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\"" << attr("contype", num(kGroundBit))
    << " conaffinity=\"0\" rgba=\"0.85 0.85 0.8 1\"/>\n";
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& ob = scene.obstacles[i];
    const double h = obstacle_height_m(scene, ob);
    o << "    <geom" << attr("name", "obstacle_" + std::to_string(i)) << " type=\"cylinder\""
      << attr("size", num(ob.radius_m) + " " + num(0.5 * h))
      << attr("pos", Eigen::Vector3d(ob.center_m.x(), ob.center_m.y(), 0.5 * h))
      << attr("contype", num(kObstacleBit)) << " conaffinity=\"0\" rgba=\"0.6 0.45 0.3 1\"/>\n";
  }
  o << "    <body name=\"frame\""
    << attr("pos", Eigen::Vector3d(scene.start_position_m.x(), scene.start_position_m.y(), t.cm_height_m))
    << attr("euler", Eigen::Vector3d(0, 0, heading_rad)) << ">\n"
    << "      <freejoint name=\"frame_free\"/>\n"
    << "      " << inertial(t.frame) << "\n"
    << "      <geom name=\"frame_box\" type=\"box\"" << attr("size", Eigen::Vector3d(0.5 * t.frame_box_size_m))
    << attr("pos", t.frame_box_centre_m) << " contype=\"0\"" << attr("conaffinity", num(kFrameAffinity))
    << " rgba=\"0.55 0.57 0.6 1\"/>\n"
    << "      <body name=\"steering_fork\"" << attr("pos", t.steering_pivot_m) << ">\n"
    << "        <joint name=\"steering\" type=\"hinge\" axis=\"0 0 1\"" << attr("damping", damping) << "/>\n"
    << "        " << inertial(t.fork) << "\n"
    << wheel(t, t.front, "        ") << "      </body>\n"
    << wheel(t, t.rear_2, "      ") << wheel(t, t.rear_3, "      ") << "    </body>\n"
    << "  </worldbody>\n";

  o << "  <actuator>\n"
    << "    <motor name=\"drive\" joint=\"front_axle\" gear=\"1\" ctrllimited=\"false\"/>\n"
    << "    <position name=\"steering_servo\" joint=\"steering\"" << attr("kp", kp) << " ctrllimited=\"false\"/>\n"
    << "  </actuator>\n"
    << "</mujoco>\n";
  return o.str();
}

}  // namespace trike
