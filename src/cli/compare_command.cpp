#include "cli/compare_command.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <thread>

#include "cli/run_support.hpp"
#include "recording/atomic_file.hpp"
#include "recording/output_path.hpp"
#include "recording/run_dir.hpp"
#include "runner/compare.hpp"
#include "runner/plant_registry.hpp"
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

// compare.json (its keys: runner/compare.hpp) is written next to one run
// directory per plant.
// With --laws L1,L2 every plant but the thesis loop runs every law (runs
// named <plant>-<law>; the thesis loop's v += a dt is the thesis law, so it
// runs that one only, as "thesis-thesis").

namespace trike::cli {

namespace {

struct CompareOptions {
  std::string scene_path;
  std::string out_dir;
  std::string plants = "thesis,exact,bullet";
  std::string laws;            // empty: the scene's controller.law, runs named <plant>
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

std::vector<std::string> split_laws(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    if (name != "thesis" && name != "curvature")
      throw InputError("--laws: unknown law '" + name + "' (valid: thesis, curvature)");
    if (std::find(out.begin(), out.end(), name) != out.end()) throw InputError("--laws: '" + name + "' listed twice");
    out.push_back(name);
  }
  if (!list.empty() && out.empty()) throw InputError("--laws: no law given");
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
  std::cout << std::left << std::setw(18) << "run" << std::setw(10) << "outcome" << std::setw(10) << "reach_s"
            << std::setw(10) << "path_m" << std::setw(12) << "clearance_m" << "\n";
  for (const auto& name : j["plants"]) {
    const auto& r = j["runs"][name.get<std::string>()];
    std::cout << std::left << std::setw(18) << name.get<std::string>() << std::setw(10) << fmt(r["outcome"])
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
  for (const auto& item : j["bullet_runs"].items()) {
    const auto& b = item.value();
    std::cout << item.key() << ": max lateral slip " << std::scientific << std::setprecision(2)
              << b["max_lateral_slip_mps"].get<double>() << " m/s; G vs Block B rms " << std::fixed
              << std::setprecision(3) << b["contact_G_vs_block_b_rms_N"].get<double>() << " N (rear side summed "
              << b["contact_G_vs_block_b_rms_rear_side_sum_N"].get<double>() << " N); accel residual rms "
              << b["accel_residual_rms_mps2"].get<double>() << " of " << b["accel_cmd_rms_mps2"].get<double>()
              << " m/s^2 (vs feasible part " << b["accel_residual_vs_feasible_rms_mps2"].get<double>()
              << ", vs Block B input " << b["accel_residual_vs_block_b_input_rms_mps2"].get<double>()
              << "); G vs Block B fed the feasible part " << b["contact_G_vs_block_b_feasible_rms_N"].get<double>()
              << " N\n";
  }
  std::cout.flush();
}

void compare(const CompareOptions& o) {
  // Every input is checked before --out is touched.
  const Scene scene = load_scene(o.scene_path);
  const std::vector<std::string> plants = split_plants(o.plants);
  const std::vector<std::string> laws = split_laws(o.laws);
  // A plant that does not run every law (the thesis loop) runs the thesis law only.
  auto runs_law = [](const std::string& plant, const std::string& law) {
    const PlantDescriptor* d = find_plant_descriptor(plant);
    return law == "thesis" || !d || d->runs_every_law;
  };
  if (!laws.empty() && std::none_of(laws.begin(), laws.end(), [&](const std::string& law) {
        return std::any_of(plants.begin(), plants.end(), [&](const std::string& p) { return runs_law(p, law); });
      }))
    throw InputError("--laws: the thesis loop runs the thesis law only, so --plants thesis with --laws " + o.laws +
                     " runs nothing");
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
  // One group of runs per law (a single group named by plant without --laws).
  struct Group {
    std::string suffix;         // "" or "-<law>"
    std::vector<std::string> runs, plants;
  };
  std::vector<Group> groups;
  if (laws.empty()) {
    groups.push_back({"", plants, plants});
  } else {
    for (const auto& law : laws) {
      Group g{"-" + law, {}, {}};
      for (const auto& plant : plants)
        if (runs_law(plant, law)) {
          g.runs.push_back(plant + g.suffix);
          g.plants.push_back(plant);
        }
      if (!g.runs.empty()) groups.push_back(g);
    }
  }

  check_output_dir(o.out_dir);
  for (const Group& g : groups)
    for (const auto& name : g.runs) check_output_dir((std::filesystem::path(o.out_dir) / name).string(), {o.scene_path});
  for (const char* name : {"compare.json", "compare.png"})
    check_not_an_input("--out", (std::filesystem::path(o.out_dir) / name).string(), {o.scene_path});

  // Every (plant, law) run, in order: its name, plant and scene.
  struct Job {
    std::string name, plant;
    Scene scene;
  };
  std::vector<Job> job_list;
  for (const Group& g : groups) {
    Scene s = scene;
    if (!g.suffix.empty()) {
      s.law.law = g.suffix == "-curvature" ? ControlLaw::Curvature : ControlLaw::Thesis;
      if (s.law.law == ControlLaw::Curvature) s.law.block_b_accel = BlockBAccel::Command;  // thesis law only
    }
    for (size_t i = 0; i < g.runs.size(); ++i) job_list.push_back({g.runs[i], g.plants[i], s});
  }

  // The runs are independent and each deterministic, so running them on
  // `jobs` threads gives the results of running them one after another; the
  // slowest (Bullet) start first. An error is rethrown after all joined, the
  // first in run order.
  std::vector<RunResult> runs(job_list.size());
  std::vector<std::exception_ptr> errors(job_list.size());
  std::vector<std::size_t> order(job_list.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto cost = [&](std::size_t i) {
    const PlantDescriptor* d = find_plant_descriptor(job_list[i].plant);
    return d ? d->relative_cost_per_period : 1.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < order.size(); k = next++) {
      const std::size_t i = order[k];
      const Job& job = job_list[i];
      try {
        std::unique_ptr<Plant> plant = make_plant(job.plant, job.scene);
        std::unique_ptr<ObstacleSensor> sensor = make_sensor(job.scene);
        ThesisController controller = make_controller(job.scene);
        runs[i] = run_closed_loop(job.scene, *plant, *sensor, controller);
        const std::string dir = (std::filesystem::path(o.out_dir) / job.name).string();
        write_run_dir(dir, job.scene, runs[i], plant_settings_json(job.plant, job.scene));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned jobs = o.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : o.jobs;
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(jobs, job_list.size()); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::map<std::string, RunResult> results;
  std::vector<std::string> run_names;
  for (std::size_t i = 0; i < job_list.size(); ++i) {
    results.emplace(job_list[i].name, std::move(runs[i]));
    run_names.push_back(job_list[i].name);
  }

  const nlohmann::json j = compare_json(scene.name, run_names, results, laws);

  write_file_atomically((std::filesystem::path(o.out_dir) / "compare.json").string(), j.dump(2) + "\n");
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
      "Writes DIR/<plant>/ run directories (DIR/<plant>-<law>/ with --laws), DIR/compare.json and\n"
      "DIR/compare.png; prints a table.\n"
      "Exit 0 when the runs happened (whatever their outcomes), 2 on bad input.");
  cmd->add_option("scene", options->scene_path, "scene file (TOML, keys in scenes/README.md)")->required();
  cmd->add_option("--out", options->out_dir, "output directory (created after the inputs are checked)")->required();
  cmd->add_option("--plants", options->plants, "comma-separated plants")->capture_default_str();
  cmd->add_option("--laws", options->laws,
                  "comma-separated control laws (thesis, curvature): every plant but the thesis loop runs each, "
                  "runs named <plant>-<law>");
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
