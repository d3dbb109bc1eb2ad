#pragma once
// Building plants and sensors from a scene by name. The plants come from the
// plant registry (runner/plant_registry.hpp).

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "controller/thesis_controller.hpp"
#include "model/obstacle_sensor.hpp"
#include "model/plant.hpp"
#include "scene/scene.hpp"

namespace trike {

// Names accepted by make_plant: the registry's, {"thesis", "exact", "bullet"}.
const std::vector<std::string>& plant_names();

// A plant starting at the scene's start pose. Unknown name: InputError
// listing the valid names.
std::unique_ptr<Plant> make_plant(const std::string& name, const Scene& scene);

// The scene's sensor ([sensor] kind): exact geometry, or the raycast ring.
std::unique_ptr<ObstacleSensor> make_sensor(const Scene& scene);

struct RangeRingSettings;  // bullet_world/range_ring.hpp

// The raycast sensor of the scene for any plant ([sensor] rays, range_m,
// noise_std_m, beam_width_deg, beam_rays, dropout_probability, seed; the ring
// sits at bullet.cm_height_m): rays cast by Bullet through a static world of
// the scene's obstacles (bullet_world/obstacle_ray_world.hpp). Defined in
// builds with Bullet (TRIKE_WITH_BULLET), as is the next.
std::unique_ptr<ObstacleSensor> make_raycast_sensor(const Scene& scene);
// The ring's settings read from the scene's [sensor] table, the one mapping.
RangeRingSettings range_ring_settings(const Scene& scene);
// Its settings for summary.json "settings".
nlohmann::json raycast_sensor_settings_json(const Scene& scene);

// The thesis controller configured from the scene.
ThesisController make_controller(const Scene& scene);

// The settings of the named plant and of the sensor as recorded under
// "settings" in summary.json.
nlohmann::json plant_settings_json(const std::string& name, const Scene& scene);

}  // namespace trike
