// libFuzzer harness: the scene loader on arbitrary bytes. Any input must
// either load into a scene that passes validate_scene() or raise InputError;
// any other exception, crash, leak or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const trike::Scene scene = trike::load_scene_from_string(text, "fuzz.toml");
    trike::validate_scene(scene);  // what loaded must be valid by the loader's own checks
  } catch (const trike::InputError&) {
  }
  return 0;
}
