// libFuzzer harness: what `trike render` reads from a run directory, on
// arbitrary bytes. The input holds up to three files separated by NUL bytes
// (which none of them may contain as text): trajectory.csv, summary.json and
// scene.toml. They are written into a scratch run directory; load_run must
// give a track whose rows are finite and sorted in time within the scene
// limits, or raise InputError, and the scene loader must load scene.toml or
// raise InputError. Seeds: tests/fuzz/corpus/render/ (a recorded run, cut short).

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "render/run_data.hpp"
#include "scene/scene_loader.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("trike_render_fuzzer_" + std::to_string(::getpid())) / "run";
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write(const fs::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t a = input.find('\0');
  const std::size_t b = a == std::string_view::npos ? a : input.find('\0', a + 1);
  const std::string_view trajectory = input.substr(0, a);
  const std::string_view summary = a == std::string_view::npos ? std::string_view() : input.substr(a + 1, b - a - 1);
  const std::string_view scene = b == std::string_view::npos ? std::string_view() : input.substr(b + 1);
  const fs::path& dir = scratch_dir();
  write(dir / "trajectory.csv", trajectory);
  write(dir / "summary.json", summary);
  write(dir / "scene.toml", scene);
  try {
    const trike::render::RunTrack track = trike::render::load_run(dir);
    if (track.t_s.empty() || track.position_m.size() != track.t_s.size()) std::abort();
    for (std::size_t i = 0; i < track.t_s.size(); ++i) {
      if (!std::isfinite(track.t_s[i]) || !track.position_m[i].allFinite()) std::abort();
      if (i > 0 && track.t_s[i] < track.t_s[i - 1]) std::abort();
    }
    if (track.scene.obstacles.size() > trike::kMaxObstacles) std::abort();
    if (track.sensor_rays < 0 || track.sensor_rays > trike::kMaxRays) std::abort();
    if (!(track.scene.influence_radius_m <= trike::kMaxCoordinate_m)) std::abort();
  } catch (const trike::InputError&) {
  }
  try {
    (void)trike::load_scene((dir / "scene.toml").string());
  } catch (const trike::InputError&) {
  }
  return 0;
}
