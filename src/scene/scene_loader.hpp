#pragma once
// Loading a scene from a TOML file (scenes/*.toml, keys in scenes/README.md).
//
// Every problem is an InputError whose message names the file, the line and
// column, the key and what was expected, e.g.
//   scenes/x.toml:12:1: [obstacles][0].radius_m: expected a number > 0, got -2
// Unknown keys are errors and the nearest valid key is suggested.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/input_error.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"

namespace trike {

// The limits (kMaxControlPeriods, kMaxObstacles, ...) are in scene/limits.hpp.

// The name in `names` nearest to `word` (optimal string alignment distance,
// case-insensitive), for "did you mean" suggestions.
std::string nearest_valid_name(const std::string& word, const std::vector<std::string>& names);

// Reads, checks and resolves the scene in `path`. Scene::source_path = path.
Scene load_scene(const std::string& path);

// Same, from TOML text; `source_name` is used in messages and as source_path.
Scene load_scene_from_string(const std::string& toml_text, const std::string& source_name);

// Semantic checks of a scene built in code (the loader runs them too):
// positive radii and time steps, finite non-negative gains, start and goal
// outside every obstacle, robot parameters valid. Throws InputError naming
// the key (and `scene.source_path` when set).
void validate_scene(const Scene& scene);

}  // namespace trike
