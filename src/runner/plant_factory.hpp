#pragma once
// Building plants and sensors from a scene by name. Each plant's area adds
// its branch in plant_factory.cpp.

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "runner/obstacle_sensor.hpp"
#include "runner/plant.hpp"
#include "scene/scene.hpp"

namespace trike {

// Names accepted by make_plant, e.g. {"thesis", "exact", "bullet"}.
const std::vector<std::string>& plant_names();

// A plant starting at the scene's start pose. Unknown name: InputError
// listing the valid names.
std::unique_ptr<Plant> make_plant(const std::string& name, const Scene& scene);

// The scene's sensor ([sensor] kind): exact geometry; raycast needs the Bullet
// world and is added by that area.
std::unique_ptr<ObstacleSensor> make_sensor(const Scene& scene);

// The thesis controller configured from the scene.
ThesisController make_controller(const Scene& scene);

// The settings of the named plant and of the sensor as recorded under
// "settings" in summary.json.
nlohmann::json plant_settings_json(const std::string& name, const Scene& scene);

}  // namespace trike
