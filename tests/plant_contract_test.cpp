// One contract for every registered plant (runner/plant_registry.hpp): built
// from a scene by its descriptor, it advances under the thesis controller
// and open loop, its state stays finite, it reports typed outputs, and after
// reset() the same inputs give the same results bit for bit. A plant added to
// the registry is tested here without a line of this file changing.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "controller_drive.hpp"
#include "recording/scene_toml.hpp"
#include "runner/plant_factory.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

bool finite(const PlanarState& s) {
  bool ok = s.position_m.allFinite() && std::isfinite(s.heading_rad) && s.velocity_mps.allFinite() &&
            std::isfinite(s.yaw_rate_radps) && std::isfinite(s.steer_rad) && std::isfinite(s.steer_rate_radps);
  for (double w : s.wheel_rate_radps) ok = ok && std::isfinite(w);
  return ok;
}

bool finite(const WheelForces& f) {
  for (int i = 0; i < 3; ++i)
    if (!f.reaction_N[i].allFinite() || !f.friction_N[i].allFinite()) return false;
  return true;
}

bool finite(const StepReport& r) {
  bool ok = std::isfinite(r.applied_drive_torque_Nm) && (!r.forces || finite(*r.forces));
  if (r.contact) {
    for (int i = 0; i < 3; ++i)
      ok = ok && std::isfinite(r.contact->normal_force_N[i]) && r.contact->slip_mps[i].allFinite() &&
           std::isfinite(r.contact->wheel_angle_rad[i]);
    ok = ok && r.contact->accel_realized_world_mps2.allFinite() && std::isfinite(r.contact->cm_height_m) &&
         std::isfinite(r.contact->roll_rad) && std::isfinite(r.contact->pitch_rad);
  }
  if (r.energy)
    ok = ok && std::isfinite(r.energy->kinetic_energy_J) && std::isfinite(r.energy->steer_torque_Nm) &&
         std::isfinite(r.energy->drive_work_J) && std::isfinite(r.energy->steer_work_J);
  return ok;
}

// Bitwise equality: reset() promises the same doubles, not nearly the same.
bool same(const PlanarState& a, const PlanarState& b) {
  return a.position_m == b.position_m && a.heading_rad == b.heading_rad && a.velocity_mps == b.velocity_mps &&
         a.yaw_rate_radps == b.yaw_rate_radps && a.steer_rad == b.steer_rad &&
         a.steer_rate_radps == b.steer_rate_radps && a.wheel_rate_radps == b.wheel_rate_radps;
}

// The default scene (start (1, 1), goal (10, 10), no obstacles), as a plant
// sees it from a scene file.
Scene contract_scene() {
  Scene s;
  s.name = "plant_contract";
  s.duration_s = 2.0;
  return s;
}

constexpr int kPeriods = 200;  // 2 s at the scene's 10 ms

struct Trace {
  std::vector<PlanarState> states;
  std::vector<StepReport> reports;
};

// Closed loop under the thesis controller, as the runner drives it.
Trace closed_loop(Plant& plant, const Scene& scene) {
  ThesisController controller = make_controller(scene);
  Trace t;
  for (int k = 0; k < kPeriods; ++k) {
    t.states.push_back(plant.state());
    t.reports.push_back(advance_with(plant, controller.update(t.states.back(), {}), scene.control_period_s));
  }
  t.states.push_back(plant.state());
  return t;
}

class PlantContract : public ::testing::TestWithParam<std::string> {
 protected:
  const PlantDescriptor& descriptor() const { return *find_plant_descriptor(GetParam()); }
};

TEST_P(PlantContract, IsBuiltByItsDescriptorUnderItsName) {
  const std::unique_ptr<Plant> plant = descriptor().make(contract_scene());
  ASSERT_NE(plant, nullptr);
  EXPECT_EQ(plant->name(), GetParam());
  EXPECT_EQ(make_plant(GetParam(), contract_scene())->name(), GetParam());
}

TEST_P(PlantContract, StartsAtTheScenesStartPoseAtRest) {
  const Scene scene = contract_scene();
  const PlanarState s = descriptor().make(scene)->state();
  EXPECT_TRUE(finite(s));
  // Bullet settles its CM a contact-solver hair off the nominal pose; 1 mm and
  // 1 mm/s are far below anything the controller reacts to.
  EXPECT_LT((s.position_m - scene.start_position_m).norm(), 1e-3);
  EXPECT_LT(s.velocity_mps.norm(), 1e-3);
}

TEST_P(PlantContract, AdvancesTowardTheGoalStaysFiniteAndReportsTypedOutputs) {
  const Scene scene = contract_scene();
  const std::unique_ptr<Plant> plant = descriptor().make(scene);
  const Trace t = closed_loop(*plant, scene);
  for (std::size_t k = 0; k < t.states.size(); ++k) ASSERT_TRUE(finite(t.states[k])) << "period " << k;
  for (std::size_t k = 0; k < t.reports.size(); ++k) {
    ASSERT_TRUE(finite(t.reports[k])) << "period " << k;
    // Every plant models the wheel forces; the optional parts are fixed per
    // plant, so each report has the same ones as the first.
    EXPECT_TRUE(t.reports[k].forces.has_value()) << "period " << k;
    EXPECT_EQ(t.reports[k].contact.has_value(), t.reports[0].contact.has_value());
    EXPECT_EQ(t.reports[k].energy.has_value(), t.reports[0].energy.has_value());
  }
  // The impedance law pulls the robot from rest toward the goal 12.7 m away:
  // after 2 s it has moved and is closer (any working plant; the distance
  // covered differs between plants, not its sign).
  const double d0 = (t.states.front().position_m - scene.goal_position_m).norm();
  const double d1 = (t.states.back().position_m - scene.goal_position_m).norm();
  EXPECT_LT(d1, d0 - 0.01);
}

TEST_P(PlantContract, AdvancesOpenLoopWithoutAResolvedCommand) {
  const Scene scene = contract_scene();
  const std::unique_ptr<Plant> plant = descriptor().make(scene);
  for (int k = 0; k < 100; ++k) {
    const StepReport r = plant->advance(Actuation{0.2, 0.1}, scene.control_period_s);
    ASSERT_TRUE(finite(r)) << "period " << k;
    ASSERT_TRUE(finite(plant->state())) << "period " << k;
  }
  // A forward drive torque on the front wheel from rest moves the CM.
  EXPECT_GT((plant->state().position_m - scene.start_position_m).norm(), 1e-3);
}

TEST_P(PlantContract, GivesTheSameResultsBitForBitAfterReset) {
  const Scene scene = contract_scene();
  const std::unique_ptr<Plant> plant = descriptor().make(scene);
  const PlanarState initial = plant->state();
  const Trace first = closed_loop(*plant, scene);
  plant->reset();
  EXPECT_TRUE(same(plant->state(), initial));
  const Trace second = closed_loop(*plant, scene);
  ASSERT_EQ(first.states.size(), second.states.size());
  for (std::size_t k = 0; k < first.states.size(); ++k)
    ASSERT_TRUE(same(first.states[k], second.states[k])) << "period " << k;
  for (std::size_t k = 0; k < first.reports.size(); ++k) {
    EXPECT_EQ(first.reports[k].applied_drive_torque_Nm, second.reports[k].applied_drive_torque_Nm);
    ASSERT_EQ(first.reports[k].forces.has_value(), second.reports[k].forces.has_value());
    if (first.reports[k].forces)
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(first.reports[k].forces->friction_N[i], second.reports[k].forces->friction_N[i]);
        EXPECT_EQ(first.reports[k].forces->reaction_N[i], second.reports[k].forces->reaction_N[i]);
      }
  }
}

TEST_P(PlantContract, ItsSettingsAndSceneTableAreRecordedAndReadBack) {
  Scene scene = contract_scene();
  const nlohmann::json settings = plant_settings_json(GetParam(), scene);
  EXPECT_EQ(settings.at("plant"), GetParam());
  EXPECT_TRUE(settings.at(GetParam()).is_object());
  EXPECT_FALSE(settings.at(GetParam()).empty());
  // scene.toml holds the plant's table, and the loader reads it back to the
  // same table.
  const TomlTable written = descriptor().toml_table(scene);
  ASSERT_FALSE(written.empty());
  const std::string toml = scene_to_toml(scene);
  EXPECT_NE(toml.find("\n[" + GetParam() + "]\n"), std::string::npos);
  const Scene loaded = load_scene_from_string(toml, "contract.toml");
  EXPECT_EQ(descriptor().toml_table(loaded), written);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(EveryRegisteredPlant, PlantContract, ::testing::ValuesIn(plant_names()), test_name);

TEST(PlantRegistry, NamesAreUniqueAndFindable) {
  const std::vector<std::string>& names = plant_names();  // the runnable ones
  ASSERT_LE(names.size(), plant_registry().size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    ASSERT_NE(find_plant_descriptor(names[i]), nullptr);
    EXPECT_EQ(find_plant_descriptor(names[i])->name, names[i]);
    EXPECT_TRUE(find_plant_descriptor(names[i])->make);
    for (std::size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
  }
  EXPECT_EQ(find_plant_descriptor("mujoco"), nullptr);
  EXPECT_THROW(make_plant("mujoco", contract_scene()), InputError);
}

}  // namespace
}  // namespace trike
