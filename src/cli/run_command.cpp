#include "cli/run_command.hpp"

#include <iostream>
#include <memory>

#include "cli/run_support.hpp"
#include "recording/run_dir.hpp"
#include "scene/scene_loader.hpp"

namespace trike::cli {

namespace {
struct RunOptionsCli {
  std::string scene_path;
  std::string plant = "thesis";
  std::string out_dir;
};

void run(const RunOptionsCli& o) {
  // Everything that can be wrong with the input is checked before --out is touched.
  const Scene scene = load_scene(o.scene_path);
  check_output_dir(o.out_dir, {o.scene_path});
  std::unique_ptr<Plant> plant = make_plant(o.plant, scene);
  std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);

  const RunResult result = run_closed_loop(scene, *plant, *sensor, controller);
  write_run_dir(o.out_dir, scene, result, plant_settings_json(o.plant, scene));
  std::cout << one_line_summary(scene, result.summary, o.out_dir) << std::endl;
}
}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptionsCli>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scene closed loop: the thesis controller drives the plant.\n"
                                            "Writes DIR/trajectory.csv, DIR/summary.json and DIR/scene.toml.\n"
                                            "Exit 0 when the run happened (whatever its outcome), 2 on bad input.");
  cmd->add_option("scene", options->scene_path, "scene file (TOML, keys in scenes/README.md)")->required();
  add_plant_option(*cmd, options->plant);
  cmd->add_option("--out", options->out_dir, "output directory (created after the inputs are checked)")->required();
  cmd->callback([options] { run(*options); });
}

}  // namespace trike::cli
