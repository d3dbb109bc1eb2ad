// trike_mujoco_check: the rolling checks (rolling_check.hpp) on the exact
// plant, Bullet and MuJoCo, printed as JSON for tools/mujoco_table.py.
//
//   trike_mujoco_check [--contact KEY=VALUE ...] [--plants exact,bullet,mujoco] [--physics-step SECONDS]
//                      [--wheel-shape sphere|cylinder]
//   trike_mujoco_check --load FILE.xml OBSTACLES
//
// --load compiles an MJCF written by `trike export` (tests/export_check.sh):
// it must hold the tricycle's five bodies, OBSTACLES obstacle cylinders,
// stand on exactly three wheel contacts and stay finite over 1 s at rest.
//
// KEY is a field of MjcfContact (condim, cone, impratio, timeconst_in_steps,
// dampratio, solimp_dmin, solimp_dmax, solimp_width_m, noslip_iterations,
// integrator, solver_iterations, solver_tolerance): the contact-settings study
// of src/export/README.md runs MuJoCo with each choice changed in turn.

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "rolling_check.hpp"

namespace {

using trike::MjcfContact;

bool set_contact(MjcfContact& c, const std::string& key, const std::string& value, std::string& storage) {
  if (key == "condim") c.condim = std::stoi(value);
  else if (key == "cone") { storage = value; c.cone = storage.c_str(); }
  else if (key == "impratio") c.impratio = std::stod(value);
  else if (key == "timeconst_in_steps") c.timeconst_in_steps = std::stod(value);
  else if (key == "dampratio") c.dampratio = std::stod(value);
  else if (key == "solimp_dmin") c.solimp_dmin = std::stod(value);
  else if (key == "solimp_dmax") c.solimp_dmax = std::stod(value);
  else if (key == "solimp_width_m") c.solimp_width_m = std::stod(value);
  else if (key == "noslip_iterations") c.noslip_iterations = std::stoi(value);
  else if (key == "integrator") { storage = value; c.integrator = storage.c_str(); }
  else if (key == "solver_iterations") c.solver_iterations = std::stoi(value);
  else if (key == "solver_tolerance") c.solver_tolerance = std::stod(value);
  else return false;
  return true;
}

int load_check(const char* path, int obstacles) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path, nullptr, error, sizeof error);
  if (!m) {
    std::cerr << path << ": MuJoCo cannot load it: " << error << "\n";
    return 1;
  }
  mjData* d = mj_makeData(m);
  int problems = 0;
  auto expect = [&](bool ok, const std::string& what) {
    if (!ok) std::cerr << path << ": " << what << "\n";
    problems += !ok;
  };
  expect(m->nbody == 6, "expected 6 bodies (world and the tricycle's five), got " + std::to_string(m->nbody));
  int cylinders = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    cylinders += name && std::string(name).rfind("obstacle_", 0) == 0 && m->geom_bodyid[g] == 0;
  }
  expect(cylinders == obstacles, "expected " + std::to_string(obstacles) + " obstacles, got " + std::to_string(cylinders));
  mj_forward(m, d);
  expect(d->ncon == 3, "expected 3 wheel contacts at rest, got " + std::to_string(d->ncon));
  for (int k = 0; k < 1000; ++k) mj_step(m, d);
  bool finite = true;
  for (int i = 0; i < m->nq; ++i) finite = finite && std::isfinite(d->qpos[i]);
  expect(finite, "non-finite state after 1000 steps at rest");
  std::cout << path << ": " << m->nbody << " bodies, " << cylinders << " obstacles, " << d->ncon << " contacts\n";
  mj_deleteData(d);
  mj_deleteModel(m);
  return problems == 0 ? 0 : 1;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

int main(int argc, char** argv) {
  MjcfContact contact;
  std::vector<std::string> storage;
  storage.reserve(static_cast<size_t>(argc));
  std::vector<std::string> plants = {"exact", "bullet", "mujoco"};
  double physics_step_s = 0.0;
  trike::WheelShape wheel_shape = trike::WheelShape::Sphere;
  if (argc == 4 && std::string(argv[1]) == "--load") return load_check(argv[2], std::stoi(argv[3]));
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--contact" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      storage.emplace_back();
      if (eq == std::string::npos || !set_contact(contact, kv.substr(0, eq), kv.substr(eq + 1), storage.back())) {
        std::cerr << "trike_mujoco_check: --contact " << kv << ": expected KEY=VALUE with a field of MjcfContact\n";
        return 2;
      }
    } else if (arg == "--plants" && i + 1 < argc) {
      plants.clear();
      std::stringstream list(argv[++i]);
      for (std::string p; std::getline(list, p, ',');) plants.push_back(p);
    } else if (arg == "--physics-step" && i + 1 < argc) {
      physics_step_s = std::stod(argv[++i]);
    } else if (arg == "--wheel-shape" && i + 1 < argc) {
      wheel_shape = std::string(argv[++i]) == "cylinder" ? trike::WheelShape::Cylinder : trike::WheelShape::Sphere;
    } else {
      std::cerr << "usage: trike_mujoco_check [--contact KEY=VALUE ...] [--plants exact,bullet,mujoco] "
                   "[--physics-step SECONDS] [--wheel-shape sphere|cylinder]\n";
      return 2;
    }
  }

  nlohmann::json out;
  out["duration_s"] = trike::kRollingCheckDuration_s;
  out["mujoco_version"] = mj_versionString();
  out["contact"] = {{"condim", contact.condim}, {"cone", contact.cone}, {"impratio", contact.impratio},
                    {"timeconst_in_steps", contact.timeconst_in_steps}, {"dampratio", contact.dampratio},
                    {"solimp", {contact.solimp_dmin, contact.solimp_dmax, contact.solimp_width_m}},
                    {"noslip_iterations", contact.noslip_iterations}, {"integrator", contact.integrator},
                    {"solver_iterations", contact.solver_iterations}, {"solver_tolerance", contact.solver_tolerance}};
  for (const trike::RollingScenario& scenario : trike::rolling_scenarios()) {
    trike::Scene scene = trike::rolling_check_scene(scenario, physics_step_s);
    scene.bullet.wheel_shape = wheel_shape;
    nlohmann::json& s = out["scenarios"][scenario.name];
    s["physics_step_s"] = scene.bullet.physics_step_s;
    if (scenario.steer_rad != 0.0)
      s["turn_radius_closed_form_m"] = trike::turn_radius_closed_form_m(scene.robot, scenario.steer_rad);
    for (const std::string& plant : plants) {
      const trike::RollingRun r = trike::run_rolling_check(plant, scene, scenario, contact);
      nlohmann::json& j = s["plants"][plant];
      j = {{"x_m", r.final_state.position_m.x()},
           {"y_m", r.final_state.position_m.y()},
           {"heading_rad", r.final_state.heading_rad},
           {"speed_mps", r.final_speed_mps},
           {"speed_at_second_row_mps", r.speed_at_second_row_mps},
           {"turn_radius_m", finite_or_null(r.turn_radius_m)},
           {"max_lateral_slip_mps", r.max_lateral_slip_mps},
           {"max_rolling_slip_mps", r.max_rolling_slip_mps},
           {"final_lateral_slip_mps", r.final_lateral_slip_mps},
           {"final_rolling_slip_mps", r.final_rolling_slip_mps},
           {"cm_height_change_m", r.cm_height_change_m},
           {"total_mass_kg", r.total_mass_kg}};
      if (scenario.drive_torque_Nm != 0.0)
        j["speed_closed_form_mps"] = trike::straight_speed_closed_form_mps(
            scene.robot, r.total_mass_kg, scenario.drive_torque_Nm, trike::kRollingCheckDuration_s);
    }
  }
  std::cout << out.dump(2) << std::endl;
  return 0;
}
