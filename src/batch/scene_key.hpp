#pragma once
// One scene key set by its dotted path ("controller.stiffness_N_per_m",
// "obstacles[0].radius_m"), as sweep axes name them (batch_plan.hpp). Shared
// by sweeps and the Python module's Scene.set.

#include <string>
#include <toml++/toml.h>

namespace trike::batch {

// Sets `path` in a scene's parsed TOML `root` to `value`, creating missing
// tables, exactly as a sweep axis does. Throws std::invalid_argument when the
// path is malformed or runs through something that is not a table (or not an
// existing element of an array of tables). The key and the value are checked
// by the scene loader, which the result has to go through.
void set_scene_key(toml::table& root, const std::string& path, const toml::node& value);

}  // namespace trike::batch
