#include "cli/compare_command.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <thread>

#include "cli/run_support.hpp"
#include "recording/output_path.hpp"
#include "runner/compare.hpp"
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

// compare.json (its keys: runner/compare.hpp) is written next to one run
// directory per plant.

namespace trike::cli {

namespace {

struct CompareOptions {
  std::string scene_path;
  std::string out_dir;
  std::string plants = "thesis,exact,bullet";
  bool figure = true;          // DIR/compare.png
  std::string video;           // optional MP4/GIF path
  std::string view = "top";    // view of the video
  std::string size = "1280x720";
  std::string gl = "osmesa";
  unsigned jobs = 0;           // plants run at a time (0: one per core)
};

std::vector<std::string> split_plants(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string name;
  const auto& valid = plant_names();
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      std::string names;
      for (const auto& n : valid) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--plants: unknown plant '" + name + "' (valid: " + names + ")");
    }
    if (std::find(out.begin(), out.end(), name) != out.end())
      throw InputError("--plants: '" + name + "' listed twice");
    out.push_back(name);
  }
  if (out.empty()) throw InputError("--plants: no plant given");
  return out;
}

std::string fmt(const nlohmann::json& v, int precision = 3) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v.get<double>();
  return s.str();
}

void print_table(const nlohmann::json& j) {
  std::cout << "compare " << printable(j["scene"].get<std::string>()) << "\n";
  std::cout << std::left << std::setw(8) << "plant" << std::setw(10) << "outcome" << std::setw(10) << "reach_s"
            << std::setw(10) << "path_m" << std::setw(12) << "clearance_m" << "\n";
  for (const auto& name : j["plants"]) {
    const auto& r = j["runs"][name.get<std::string>()];
    std::cout << std::left << std::setw(8) << name.get<std::string>() << std::setw(10) << fmt(r["outcome"])
              << std::setw(10) << fmt(r["reach_time_s"], 2) << std::setw(10) << fmt(r["path_length_m"], 2)
              << std::setw(12) << fmt(r["min_clearance_m"]) << "\n";
  }
  for (const auto& p : j["pairs"]) {
    std::cout << p["plants"][0].get<std::string>() << " vs " << p["plants"][1].get<std::string>()
              << ": position rms " << fmt(p["position_rms_m"]) << " m, max " << fmt(p["position_max_m"])
              << " m; heading rms " << fmt(p["heading_rms_rad"]) << " rad; reach time diff "
              << fmt(p["reach_time_difference_s"], 2) << " s; torque rms diff "
              << fmt(p["drive_torque_rms_difference_Nm"]) << " N m\n";
  }
  if (j.contains("bullet")) {
    const auto& b = j["bullet"];
    std::cout << "bullet: max lateral slip " << std::scientific << std::setprecision(2)
              << b["max_lateral_slip_mps"].get<double>() << " m/s; G vs Block B rms " << std::fixed
              << std::setprecision(3) << b["contact_G_vs_block_b_rms_N"].get<double>() << " N (rear side summed "
              << b["contact_G_vs_block_b_rms_rear_side_sum_N"].get<double>() << " N); accel residual rms "
              << b["accel_residual_rms_mps2"].get<double>() << " of " << b["accel_cmd_rms_mps2"].get<double>()
              << " m/s^2\n";
  }
  std::cout.flush();
}

void compare(const CompareOptions& o) {
  // Every input is checked before --out is touched.
  const Scene scene = load_scene(o.scene_path);
  const std::vector<std::string> plants = split_plants(o.plants);
  // One thread per job: beyond 256 a typo would spawn thousands of threads.
  if (o.jobs > 256)
    throw InputError("--jobs: expected an integer in [1, 256] (0: one per core), got " + std::to_string(o.jobs));
  render::RenderOptions render_options;
  render_options.view = render::parse_view(o.view);
  std::tie(render_options.width, render_options.height) = render::parse_size(o.size);
  render_options.backend = render::parse_backend(o.gl);
  render::validate(render_options);
  std::optional<std::filesystem::path> video;
  if (!o.video.empty()) {
    video = o.video;
    const render::OutputKind kind = render::output_kind(*video);
    if (kind != render::OutputKind::Mp4 && kind != render::OutputKind::Gif)
      throw InputError("--video " + o.video + ": expected a .mp4 or .gif file");
    check_output_file("--video", o.video, /*create_parents=*/true);
    check_not_an_input("--video", o.video, {o.scene_path});
  }
  check_output_dir(o.out_dir);
  for (const auto& name : plants) check_output_dir((std::filesystem::path(o.out_dir) / name).string(), {o.scene_path});
  for (const char* name : {"compare.json", "compare.png"})
    check_not_an_input("--out", (std::filesystem::path(o.out_dir) / name).string(), {o.scene_path});

  // The plants are independent and each run deterministic, so running them
  // on `jobs` threads gives the results of running them one after another;
  // the slowest (Bullet) starts first. An error is rethrown after all joined,
  // the first in plant order.
  std::vector<RunResult> runs(plants.size());
  std::vector<std::exception_ptr> errors(plants.size());
  std::vector<std::size_t> order(plants.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return plants[i] == "bullet"; });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < order.size(); k = next++) {
      const std::size_t i = order[k];
      try {
        std::unique_ptr<Plant> plant = make_plant(plants[i], scene);
        std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
        ThesisController controller = make_controller(scene);
        runs[i] = run_closed_loop(scene, *plant, *sensor, controller);
        const std::string dir = (std::filesystem::path(o.out_dir) / plants[i]).string();
        write_run_dir(dir, scene, runs[i], plant_settings_json(plants[i], scene));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned jobs = o.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : o.jobs;
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(jobs, plants.size()); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::map<std::string, RunResult> results;
  for (std::size_t i = 0; i < plants.size(); ++i) results.emplace(plants[i], std::move(runs[i]));

  const nlohmann::json j = compare_json(scene.name, plants, results);

  const std::filesystem::path path = std::filesystem::path(o.out_dir) / "compare.json";
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
  print_table(j);

  // Figures come from the recorded runs, never from rerunning physics.
  if (o.figure || video) {
    if (video && video->has_parent_path()) std::filesystem::create_directories(video->parent_path());
    const render::CompareFigures written = render::write_compare_figures(o.out_dir, video, render_options);
    std::cout << "figure: " << written.figure.string() << "\n";
    if (written.video) std::cout << "video: " << written.video->string() << "\n";
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Run a scene closed loop on several plants and compare them against Bullet.\n"
      "Writes DIR/<plant>/ run directories, DIR/compare.json and DIR/compare.png; prints a table.\n"
      "Exit 0 when the runs happened (whatever their outcomes), 2 on bad input.");
  cmd->add_option("scene", options->scene_path, "scene file (TOML, keys in scenes/README.md)")->required();
  cmd->add_option("--out", options->out_dir, "output directory (created after the inputs are checked)")->required();
  cmd->add_option("--plants", options->plants, "comma-separated plants")->capture_default_str();
  cmd->add_flag("!--no-figure", options->figure, "do not write DIR/compare.png (top view of every plant)");
  cmd->add_option("--video", options->video, "also write this video of the runs (.mp4 or .gif)");
  cmd->add_option("--view", options->view, "view of the video: top or chase")->capture_default_str();
  cmd->add_option("--size", options->size, "video size WxH, even")->capture_default_str();
  cmd->add_option("--gl", options->gl, "offscreen OpenGL backend: osmesa or egl")->capture_default_str();
  cmd->add_option("--jobs", options->jobs, "plants run at a time (0: one per core); results do not depend on it")
      ->capture_default_str();
  cmd->callback([options] { compare(*options); });
}

}  // namespace trike::cli
