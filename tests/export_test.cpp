// The export's description of the robot (src/export/tricycle_bodies.hpp)
// against the engine that builds the same robot, trike's Bullet multibody,
// and the URDF/MJCF text: escaping, exact numbers, one link per obstacle,
// bad parameters refused. MuJoCo's own reading of both files is
// tests/mujoco/mujoco_test.cpp; check_urdf's is tests/export_check.sh.

#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <string>

#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "export/mjcf_export.hpp"
#include "export/tricycle_bodies.hpp"
#include "export/urdf_export.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// A scene whose robot differs from Appendix D in every length and mass, so
// that a parameter taken from the wrong field shows.
Scene odd_robot_scene() {
  Scene s = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_10b.toml");
  TricycleParams& p = s.robot;
  p.track_width_m = 0.34;
  p.wheelbase_m = 0.45;
  p.rear_axle_to_cm_m = 0.25;
  p.front_wheel_radius_m = 0.065;
  p.rear_wheel_radius_m = 0.11;
  p.frame_mass_kg = 17.5;
  p.front_wheel_mass_kg = 0.55;
  p.rear_wheel_mass_kg = 0.9;
  p.frame_yaw_inertia_kgm2 = 0.23;
  s.bullet.cm_height_m = 0.18;
  s.bullet.friction = 0.8;
  s.start_heading_deg = 0.0;  // the multibody's world frame is then the body frame
  return s;
}

TEST(ExportBodies, ConstantsAreBulletsOwn) {
  EXPECT_EQ(kExportFrameBoxHeight_m, kFrameBoxHeight_m);
  EXPECT_EQ(kExportForkMass_kg, kForkMass_kg);
  EXPECT_EQ(kExportForkInertia_kgm2, kForkInertia_kgm2);
  EXPECT_EQ(kExportWheelWidth_m, kWheelWidth_m);
  EXPECT_EQ(kExportGravity_mps2, kGravity_mps2);
}

TEST(ExportBodies, EqualTheBulletMultibodyOfTheSameScene) {
  const Scene scene = odd_robot_scene();
  const TricycleBodies t = tricycle_bodies(scene);
  BulletPlant plant(bullet_plant_setup(scene));
  const TricycleMultiBody& tri = plant.tricycle();
  const btMultiBody& mb = tri.body();
  EXPECT_EQ(mb.getBaseMass(), t.frame.mass_kg);
  EXPECT_EQ(to_eigen(mb.getBaseInertia()), t.frame.principal_kgm2);
  EXPECT_EQ(mb.getLinkMass(tricycle_link::fork), t.fork.mass_kg);
  EXPECT_EQ(to_eigen(mb.getLinkInertia(tricycle_link::fork)), t.fork.principal_kgm2);
  const WheelBody* wheels[3] = {&t.front, &t.rear_2, &t.rear_3};
  for (int w = 0; w < 3; ++w) {
    const int link = tricycle_link::front_wheel + w;
    EXPECT_EQ(mb.getLinkMass(link), wheels[w]->inertia.mass_kg) << w;
    EXPECT_EQ(to_eigen(mb.getLinkInertia(link)), wheels[w]->inertia.principal_kgm2) << w;
    // Wheel centres relative to the frame CM (heading 0: world = body axes).
    const Eigen::Vector3d centre = tri.wheel_centre_m(w) - tri.cm_position_m();
    const Eigen::Vector3d expected = w == 0 ? t.steering_pivot_m + t.front.joint_origin_m : wheels[w]->joint_origin_m;
    EXPECT_LT((centre - expected).norm(), 1e-12) << w;
    const auto* sphere = dynamic_cast<const btSphereShape*>(tri.collider(link)->getCollisionShape());
    ASSERT_NE(sphere, nullptr) << w;
    EXPECT_EQ(sphere->getRadius(), wheels[w]->radius_m) << w;
    EXPECT_EQ(tri.collider(link)->getFriction(), t.friction) << w;
  }
  EXPECT_EQ(tri.cm_position_m().z(), t.cm_height_m);
  EXPECT_DOUBLE_EQ(tri.total_mass_kg(), t.total_mass_kg());
  // The frame CM is the planar model's body origin: c behind it the rear
  // axle, b - c ahead the front wheel.
  EXPECT_DOUBLE_EQ(t.rear_2.joint_origin_m.x(), -scene.robot.rear_axle_to_cm_m);
  EXPECT_DOUBLE_EQ(t.steering_pivot_m.x(), scene.robot.wheelbase_m - scene.robot.rear_axle_to_cm_m);
  EXPECT_DOUBLE_EQ(t.rear_2.joint_origin_m.y() - t.rear_3.joint_origin_m.y(), scene.robot.track_width_m);
}

TEST(ExportBodies, RefuseParametersThatAreNotPhysical) {
  Scene scene = odd_robot_scene();
  scene.robot.frame_mass_kg = -1.0;
  EXPECT_THROW(tricycle_bodies(scene), InputError);
  EXPECT_THROW(export_urdf_robot(scene), InputError);
  EXPECT_THROW(export_mjcf(scene), InputError);
}

TEST(ExportText, NumbersAreWrittenExactlyAndOnePerObstacle) {
  const Scene scene = odd_robot_scene();
  const std::string urdf = export_urdf_robot(scene), mjcf = export_mjcf(scene);
  EXPECT_NE(urdf.find("<mass value=\"17.5\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<sphere radius=\"0.065\"/>"), std::string::npos);
  EXPECT_NE(mjcf.find("mass=\"17.5\""), std::string::npos);
  EXPECT_NE(mjcf.find("friction=\"0.8 0 0\""), std::string::npos);
  const std::string obstacles = export_urdf_obstacles(scene);
  size_t links = 0;
  for (size_t at = obstacles.find("<link name=\"obstacle_"); at != std::string::npos;
       at = obstacles.find("<link name=\"obstacle_", at + 1))
    ++links;
  EXPECT_EQ(links, scene.obstacles.size());
  ASSERT_GE(scene.obstacles.size(), 3u);
}

TEST(ExportText, SceneNamesCannotBreakTheXml) {
  Scene scene = odd_robot_scene();
  scene.name = "a--b\" <c> & 'd' -\x01";
  for (const std::string& text : {export_urdf_robot(scene), export_urdf_obstacles(scene), export_mjcf(scene)}) {
    // Inside a comment XML allows no "--" and no trailing '-'; nowhere a control character.
    const auto open = text.find("<!--"), close = text.find("-->", open);
    ASSERT_NE(close, std::string::npos);
    const std::string comment = text.substr(open + 4, close - open - 4);
    EXPECT_EQ(comment.find("--"), std::string::npos) << comment;
    EXPECT_NE(comment.back(), '-');
    EXPECT_EQ(text.find('\x01'), std::string::npos);
  }
}

}  // namespace
}  // namespace trike
