#include "cli/export_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "export/mjcf_export.hpp"
#include "export/urdf_export.hpp"
#include "recording/atomic_file.hpp"
#include "recording/output_path.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

namespace trike::cli {

namespace {
struct ExportOptionsCli {
  std::string scene_path;
  std::string format;
  std::string out;
};

// The URDF of the obstacles goes beside the robot's: robot.urdf -> robot_obstacles.urdf.
std::string obstacles_path(const std::string& robot_path) {
  std::string stem = robot_path;
  const std::string ext = ".urdf";
  if (stem.size() > ext.size() && stem.compare(stem.size() - ext.size(), ext.size(), ext) == 0)
    stem.resize(stem.size() - ext.size());
  return stem + "_obstacles.urdf";
}

std::string obstacles_phrase(size_t n) { return std::to_string(n) + (n == 1 ? " obstacle" : " obstacles"); }

void export_scene(const ExportOptionsCli& o) {
  // Everything that can be wrong with the input is checked before a file is written.
  const Scene scene = load_scene(o.scene_path);
  std::vector<std::pair<std::string, std::string>> files;  // path, content
  std::string what;
  if (o.format == "mjcf") {
    files.emplace_back(o.out, export_mjcf(scene));
    what = "MJCF of the tricycle, the ground and " + obstacles_phrase(scene.obstacles.size());
  } else {
    files.emplace_back(o.out, export_urdf_robot(scene));
    what = "URDF of the tricycle";
    if (!scene.obstacles.empty()) {
      files.emplace_back(obstacles_path(o.out), export_urdf_obstacles(scene));
      what += "; " + files.back().first + ": URDF of " + obstacles_phrase(scene.obstacles.size());
    }
  }
  // Missing directories are created, as `trike run` creates its --out.
  for (const auto& [path, content] : files) {
    check_output_file("--out", path, /*create_parents=*/true);
    check_not_an_input("--out", path, {o.scene_path});
  }
  for (const auto& [path, content] : files) {
    try {
      const std::filesystem::path parent = std::filesystem::path(path).parent_path();
      if (!parent.empty()) std::filesystem::create_directories(parent);
      write_file_atomically(path, content);
    } catch (const std::filesystem::filesystem_error& e) {
      throw InputError(std::string("--out: ") + e.what());
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
  }
  std::cout << "wrote " << o.out << ": " << what << std::endl;
}
}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write the scene's tricycle ([robot] parameters, the 3-D choices of [bullet]) for other simulators:\n"
      "URDF (ROS, Gazebo, PyBullet; the obstacles go to FILE_obstacles.urdf beside it, FILE without .urdf)\n"
      "or MJCF (MuJoCo: robot, ground and obstacles in one file). src/export/README.md says what is in them.\n"
      "Exit 0 when written, 2 on bad input.");
  cmd->add_option("scene", options->scene_path, "scene file (TOML, keys in scenes/README.md)")->required();
  cmd->add_option("--format", options->format, "urdf or mjcf")->required()->check(CLI::IsMember({"urdf", "mjcf"}));
  cmd->add_option("--out", options->out, "output file (missing directories are created)")->required();
  cmd->callback([options] { export_scene(*options); });
}

}  // namespace trike::cli
