#pragma once
// DIR/scene.toml: the resolved scene (every key written, defaults included),
// so that `trike run DIR/scene.toml` reproduces the run on its own.
// load_scene_from_string(scene_to_toml(s)) gives back s.

#include <string>

#include "scene/scene.hpp"

namespace trike {

std::string scene_to_toml(const Scene& scene);

}  // namespace trike
