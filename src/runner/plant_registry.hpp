#pragma once
// The plant registry: one descriptor per plant, and everything above the
// plants that differs between plants goes through it (building a plant from
// a scene, its settings in summary.json, its [table] of scene.toml, its cost
// in batch scheduling). Adding a plant: ARCHITECTURE.md.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "model/plant.hpp"
#include "scene/scene.hpp"

namespace trike {

// A value of a scene TOML key: a float, an integer or a string (a choice).
using TomlScalar = std::variant<double, long long, std::string>;
using TomlTable = std::vector<std::pair<std::string, TomlScalar>>;  // key = value, in order

struct PlantDescriptor {
  std::string name;  // --plant NAME, Plant::name(), summary.json "plant", [expect] plant
  // The plant at the scene's start pose. Throws InputError for settings the
  // plant cannot run with (naming the scene file and key). Empty in a build
  // without the plant's engine (TRIKE_WITH_BULLET off): the plant is then not
  // runnable, but its scene table is still read and written.
  std::function<std::unique_ptr<Plant>(const Scene&)> make;
  // The plant's own settings for summary.json "settings" (under `name`).
  std::function<nlohmann::json(const Scene&)> settings_json;
  // Its table [name] of scene.toml: every key, defaults included, as the
  // scene loader reads them back (recording/scene_toml.cpp writes it).
  std::function<TomlTable(const Scene&)> toml_table;
  // Rough cost of one control period relative to the thesis loop (batch and
  // compare start the costliest runs first; results do not depend on it).
  double relative_cost_per_period = 1.0;
  // The controller laws it runs: false for the thesis loop, whose plant is
  // the thesis law's own loop (compare --laws runs it with the thesis law only).
  bool runs_every_law = true;
};

// The Bullet plant's setup from a scene (bullet_world/bullet_plant.hpp): what
// the registry's "bullet" entry builds (builds with Bullet only).
struct BulletPlantSetup;
BulletPlantSetup bullet_plant_setup(const Scene& scene);

// Every registered plant, in registration order (thesis, exact, bullet),
// built or not (plant_names() in plant_factory.hpp lists the runnable ones).
const std::vector<PlantDescriptor>& plant_registry();

// The descriptor named `name`, or nullptr.
const PlantDescriptor* find_plant_descriptor(const std::string& name);

}  // namespace trike
