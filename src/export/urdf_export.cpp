#include "export/urdf_export.hpp"

#include <numbers>
#include <sstream>

#include "export/xml_text.hpp"

namespace trike {
namespace {

using xml::attr;
using xml::num;
using xml::vec;

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();
// A cylinder's axis is z in URDF; a wheel's axle is y: roll by pi/2.
const Eigen::Vector3d kAxleAlongY(std::numbers::pi / 2.0, 0.0, 0.0);

std::string origin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy = kZero) {
  return "<origin" + attr("xyz", xyz) + attr("rpy", rpy) + "/>";
}

void inertial(std::ostream& o, const BodyInertia& b) {
  o << "    <inertial>\n"
    << "      " << origin(kZero) << "\n"
    << "      <mass" << attr("value", b.mass_kg) << "/>\n"
    << "      <inertia" << attr("ixx", b.principal_kgm2.x()) << attr("ixy", 0.0) << attr("ixz", 0.0)
    << attr("iyy", b.principal_kgm2.y()) << attr("iyz", 0.0) << attr("izz", b.principal_kgm2.z()) << "/>\n"
    << "    </inertial>\n";
}

void shape(std::ostream& o, const char* element, const std::string& geometry, const Eigen::Vector3d& xyz,
           const Eigen::Vector3d& rpy, const char* material) {
  o << "    <" << element << ">\n"
    << "      " << origin(xyz, rpy) << "\n"
    << "      <geometry>" << geometry << "</geometry>\n";
  if (material) o << "      <material" << attr("name", material) << "/>\n";
  o << "    </" << element << ">\n";
}

void wheel_link(std::ostream& o, const TricycleBodies& t, const WheelBody& w) {
  o << "  <link" << attr("name", w.link_name) << ">\n";
  inertial(o, w.inertia);
  const std::string cylinder = "<cylinder" + attr("radius", w.radius_m) + attr("length", t.wheel_width_m) + "/>";
  shape(o, "visual", cylinder, kZero, kAxleAlongY, "wheel_black");
  if (t.wheel_collider == WheelShape::Sphere)
    shape(o, "collision", "<sphere" + attr("radius", w.radius_m) + "/>", kZero, kZero, nullptr);
  else
    shape(o, "collision", cylinder, kZero, kAxleAlongY, nullptr);
  // PyBullet reads <contact>; Coulomb friction only, as trike's Bullet plant.
  o << "    <contact>\n"
    << "      <lateral_friction" << attr("value", t.friction) << "/>\n"
    << "      <rolling_friction" << attr("value", 0.0) << "/>\n"
    << "      <spinning_friction" << attr("value", 0.0) << "/>\n"
    << "    </contact>\n"
    << "  </link>\n";
}

void continuous_joint(std::ostream& o, const std::string& name, const std::string& parent, const std::string& child,
                      const Eigen::Vector3d& xyz, const Eigen::Vector3d& axis) {
  o << "  <joint" << attr("name", name) << attr("type", "continuous") << ">\n"
    << "    <parent" << attr("link", parent) << "/>\n"
    << "    <child" << attr("link", child) << "/>\n"
    << "    " << origin(xyz) << "\n"
    << "    <axis" << attr("xyz", axis) << "/>\n"
    << "    <dynamics" << attr("damping", 0.0) << attr("friction", 0.0) << "/>\n"
    << "  </joint>\n";
}

void transmission(std::ostream& o, const std::string& name, const std::string& joint, const std::string& interface) {
  o << "  <transmission" << attr("name", name + "_transmission") << ">\n"
    << "    <type>transmission_interface/SimpleTransmission</type>\n"
    << "    <joint" << attr("name", joint) << ">\n"
    << "      <hardwareInterface>hardware_interface/" << interface << "</hardwareInterface>\n"
    << "    </joint>\n"
    << "    <actuator" << attr("name", name) << ">\n"
    << "      <mechanicalReduction>1</mechanicalReduction>\n"
    << "    </actuator>\n"
    << "  </transmission>\n";
}

std::string servo_comment(const Scene& scene) {
  const TricycleParams& p = scene.robot;
  if (scene.steering.mode == SteeringMode::Ideal)
    return "ideal steering servo: delta = delta_r (a position servo much faster than the motion)";
  return "realistic steering servo: tau_s = k_s (delta_r - delta) - b_s delta-dot, k_s = " +
         num(scene.steering.stiffness_Nm_per_rad) + " N m/rad, b_s = " +
         num(scene.steering.damping_Nms_per_rad(p.J_w1())) + " N m s/rad";
}

}  // namespace

std::string export_urdf_robot(const Scene& scene) {
  const TricycleBodies t = tricycle_bodies(scene);
  const double deg = scene.start_heading_deg;
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- trike's tricycle, exported by `trike export` from scene \"" << xml::comment_safe(scene.name) << "\".\n"
    << "     SI units. Body frame: x forward, y toward rear wheel 2 (left), z up; the root link \"frame\" has its\n"
    << "     origin at the frame's centre of mass. Spawn it " << num(t.cm_height_m)
    << " m above the ground plane z = 0 (the scene's start:\n"
    << "     x = " << num(scene.start_position_m.x()) << " m, y = " << num(scene.start_position_m.y())
    << " m, heading " << num(deg) << " deg about z).\n"
    << "     PyBullet: loadURDF(path, [x, y, " << num(t.cm_height_m)
    << "], flags=URDF_USE_INERTIA_FROM_FILE), and set the wheel joints'\n"
    << "     default velocity motors to force 0. Ground: friction " << num(t.friction)
    << ", no rolling or spinning friction.\n"
    << "     Actuators: drive torque tau_1 on front_axle; " << servo_comment(scene) << ".\n"
    << "     Obstacles, if any: the companion *_obstacles.urdf. -->\n"
    << "<robot name=\"trike\">\n"
    << "  <material name=\"frame_grey\"><color rgba=\"0.55 0.57 0.6 1\"/></material>\n"
    << "  <material name=\"wheel_black\"><color rgba=\"0.1 0.1 0.1 1\"/></material>\n";

  o << "  <link name=\"frame\">\n";
  inertial(o, t.frame);
  const std::string box = "<box" + attr("size", t.frame_box_size_m) + "/>";
  shape(o, "visual", box, t.frame_box_centre_m, kZero, "frame_grey");
  shape(o, "collision", box, t.frame_box_centre_m, kZero, nullptr);
  o << "  </link>\n";

  continuous_joint(o, "steering", "frame", "steering_fork", t.steering_pivot_m, Eigen::Vector3d::UnitZ());
  o << "  <link name=\"steering_fork\">\n";
  inertial(o, t.fork);
  o << "  </link>\n";

  continuous_joint(o, t.front.joint_name, "steering_fork", t.front.link_name, t.front.joint_origin_m,
                   Eigen::Vector3d::UnitY());
  wheel_link(o, t, t.front);
  for (const WheelBody* w : {&t.rear_2, &t.rear_3}) {
    continuous_joint(o, w->joint_name, "frame", w->link_name, w->joint_origin_m, Eigen::Vector3d::UnitY());
    wheel_link(o, t, *w);
  }

  for (const WheelBody* w : {&t.front, &t.rear_2, &t.rear_3})
    o << "  <gazebo" << attr("reference", w->link_name) << "><mu1>" << num(t.friction) << "</mu1><mu2>"
      << num(t.friction) << "</mu2></gazebo>\n";
  o << "  <!-- " << xml::comment_safe(servo_comment(scene)) << " -->\n";
  transmission(o, "steering_servo", "steering", "PositionJointInterface");
  transmission(o, "drive", t.front.joint_name, "EffortJointInterface");
  o << "</robot>\n";
  return o.str();
}

std::string export_urdf_obstacles(const Scene& scene) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- The obstacles of scene \"" << xml::comment_safe(scene.name)
    << "\", exported by `trike export`: static vertical cylinders\n"
    << "     standing on the ground z = 0, world frame, SI units. Load with a fixed base\n"
    << "     (PyBullet: loadURDF(path, useFixedBase=True)). -->\n"
    << "<robot name=\"trike_obstacles\">\n"
    << "  <material name=\"obstacle_brown\"><color rgba=\"0.6 0.45 0.3 1\"/></material>\n"
    << "  <link name=\"world\"/>\n";
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& ob = scene.obstacles[i];
    const std::string name = "obstacle_" + std::to_string(i);
    const double h = obstacle_height_m(scene, ob);
    o << "  <joint" << attr("name", name + "_fixed") << attr("type", "fixed") << ">\n"
      << "    <parent link=\"world\"/>\n"
      << "    <child" << attr("link", name) << "/>\n"
      << "    " << origin(Eigen::Vector3d(ob.center_m.x(), ob.center_m.y(), 0.0)) << "\n"
      << "  </joint>\n"
      << "  <link" << attr("name", name) << ">\n";
    const std::string cylinder = "<cylinder" + attr("radius", ob.radius_m) + attr("length", h) + "/>";
    shape(o, "visual", cylinder, Eigen::Vector3d(0, 0, 0.5 * h), kZero, "obstacle_brown");
    shape(o, "collision", cylinder, Eigen::Vector3d(0, 0, 0.5 * h), kZero, nullptr);
    o << "  </link>\n";
  }
  o << "</robot>\n";
  return o.str();
}

}  // namespace trike
