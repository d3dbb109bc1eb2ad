#include "cli/replay_command.hpp"

#include <iostream>
#include <memory>

#include "cli/run_support.hpp"
#include "recording/run_dir.hpp"
#include "scene/scene_loader.hpp"

namespace trike::cli {

namespace {
struct ReplayOptionsCli {
  std::string scene_path;
  std::string commands_path;
  std::string plant = "thesis";
  std::string out_dir;
};

void replay(const ReplayOptionsCli& o) {
  // Everything that can be wrong with the input is checked before --out is touched.
  const Scene scene = load_scene(o.scene_path);
  const CommandSchedule schedule = read_command_file(o.commands_path);
  check_output_dir(o.out_dir, {o.scene_path, o.commands_path});
  std::unique_ptr<Plant> plant = make_plant(o.plant, scene);
  std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);

  const RunResult result = run_open_loop(scene, *plant, *sensor, schedule);
  nlohmann::json settings = plant_settings_json(o.plant, scene);
  settings["replay"] = {{"commands", o.commands_path},
                        {"command_rows", schedule.rows().size()},
                        {"command_start_s", schedule.start_time_s()},
                        {"command_end_s", schedule.end_time_s()}};
  write_run_dir(o.out_dir, scene, result, settings);
  std::cout << one_line_summary(scene, result.summary, o.out_dir) << std::endl;
}
}  // namespace

void add_replay_command(CLI::App& app) {
  auto options = std::make_shared<ReplayOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Run a scene open loop from a command file: a CSV with columns t_s, drive_torque_Nm, steer_cmd_rad\n"
      "(zero-order hold between rows; any trajectory.csv is one). The steering command goes through the\n"
      "scene's steering servo. Writes the same files as `trike run`. Exit 0 when the run happened, 2 on bad input.");
  cmd->add_option("scene", options->scene_path, "scene file (TOML, keys in scenes/README.md)")->required();
  cmd->add_option("--commands", options->commands_path, "command file (CSV)")->required();
  add_plant_option(*cmd, options->plant);
  cmd->add_option("--out", options->out_dir, "output directory (created after the inputs are checked)")->required();
  cmd->callback([options] { replay(*options); });
}

}  // namespace trike::cli
