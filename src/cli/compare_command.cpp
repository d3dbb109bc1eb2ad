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
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

// compare.json, written next to one run directory per plant:
//   "scene", "plants": [names], "runs": {plant: {outcome, reason, reach_time_s,
//   min_clearance_m, path_length_m, final_position_error_m, steps}},
//   "pairs": [{"plants": [a, b], "aligned_rows", "position_rms_m",
//     "position_max_m", "heading_rms_rad", "reach_time_difference_s" (b - a,
//     null unless both reached), "drive_torque_rms_difference_Nm"}],
//     every listed plant against bullet (every pair when bullet is not listed);
//     rows are time-aligned by control period (same t on every plant) up to
//     the shorter run;
//   "bullet": {"max_lateral_slip_mps", "contact_G_vs_block_b_rms_N" (per wheel
//     and component), "contact_G_vs_block_b_rms_rear_side_sum_N" (the rear
//     side forces summed, the split being indeterminate in the planar model,
//     eq. 3.55), "accel_residual_rms_mps2" (realized minus commanded CM
//     acceleration, world frame), "accel_cmd_rms_mps2" (its scale)}.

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

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json run_json(const RunSummary& s) {
  return {{"outcome", to_string(s.outcome)},
          {"reason", s.reason ? nlohmann::json(*s.reason) : nlohmann::json()},
          {"reach_time_s", optional_json(s.reach_time_s)},
          {"min_clearance_m", optional_json(s.min_clearance_m)},
          {"path_length_m", s.path_length_m},
          {"final_position_error_m", s.final_position_error_m},
          {"steps", s.steps}};
}

nlohmann::json pair_json(const std::string& a_name, const RunResult& a, const std::string& b_name,
                         const RunResult& b) {
  const size_t n = std::min(a.rows.size(), b.rows.size());
  double pos_sq = 0.0, pos_max = 0.0, heading_sq = 0.0, torque_sq = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const RunRecord& ra = a.rows[k];
    const RunRecord& rb = b.rows[k];
    const double d = (ra.state.position_m - rb.state.position_m).norm();
    pos_sq += d * d;
    pos_max = std::max(pos_max, d);
    const double dh = std::remainder(ra.state.heading_rad - rb.state.heading_rad, 2.0 * std::numbers::pi);
    heading_sq += dh * dh;
    const double dt = ra.drive_torque_Nm - rb.drive_torque_Nm;
    torque_sq += dt * dt;
  }
  const double inv_n = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
  nlohmann::json j = {{"plants", {a_name, b_name}},
                      {"aligned_rows", n},
                      {"position_rms_m", std::sqrt(pos_sq * inv_n)},
                      {"position_max_m", pos_max},
                      {"heading_rms_rad", std::sqrt(heading_sq * inv_n)},
                      {"drive_torque_rms_difference_Nm", std::sqrt(torque_sq * inv_n)}};
  if (a.summary.reach_time_s && b.summary.reach_time_s)
    j["reach_time_difference_s"] = *b.summary.reach_time_s - *a.summary.reach_time_s;
  else
    j["reach_time_difference_s"] = nullptr;
  return j;
}

double extra(const RunRecord& r, const std::string& name) {
  const auto it = r.extras.find(name);
  return it == r.extras.end() ? std::nan("") : it->second;
}

nlohmann::json bullet_json(const RunResult& bullet) {
  double max_slip = 0.0, g_sq = 0.0, g_side_sq = 0.0, a_sq = 0.0, a_cmd_sq = 0.0;
  int g_rows = 0, a_rows = 0;
  for (const RunRecord& r : bullet.rows) {
    if (r.extras.empty()) continue;  // the last row: nothing applied
    for (int w = 1; w <= 3; ++w) max_slip = std::max(max_slip, std::abs(extra(r, "slip_lat" + std::to_string(w) + "_mps")));
    if (r.forces) {
      for (int w = 0; w < 3; ++w) {
        const Vec2 block_b(extra(r, "blockb_Gx" + std::to_string(w + 1) + "_N"),
                           extra(r, "blockb_Gy" + std::to_string(w + 1) + "_N"));
        g_sq += (r.forces->friction_N[static_cast<size_t>(w)] - block_b).squaredNorm() / 3.0;
      }
      const Vec2 front_bb(extra(r, "blockb_Gx1_N"), extra(r, "blockb_Gy1_N"));
      const double rear_side_engine = r.forces->friction_N[1].y() + r.forces->friction_N[2].y();
      const double rear_side_bb = extra(r, "blockb_Gy2_N") + extra(r, "blockb_Gy3_N");
      g_side_sq += (r.forces->friction_N[0] - front_bb).squaredNorm() +
                   std::pow(r.forces->friction_N[1].x() - extra(r, "blockb_Gx2_N"), 2) +
                   std::pow(r.forces->friction_N[2].x() - extra(r, "blockb_Gx3_N"), 2) +
                   std::pow(rear_side_engine - rear_side_bb, 2);
      ++g_rows;
    }
    if (r.accel_cmd_world_mps2) {
      const Vec2 real(extra(r, "accel_real_x_mps2"), extra(r, "accel_real_y_mps2"));
      a_sq += (real - *r.accel_cmd_world_mps2).squaredNorm();
      a_cmd_sq += r.accel_cmd_world_mps2->squaredNorm();
      ++a_rows;
    }
  }
  auto rms = [](double sum_sq, int n) { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; };
  return {{"max_lateral_slip_mps", max_slip},
          {"contact_G_vs_block_b_rms_N", rms(g_sq, g_rows)},
          {"contact_G_vs_block_b_rms_rear_side_sum_N", rms(g_side_sq / 3.0, g_rows)},
          {"accel_residual_rms_mps2", rms(a_sq, a_rows)},
          {"accel_cmd_rms_mps2", rms(a_cmd_sq, a_rows)}};
}

std::string fmt(const nlohmann::json& v, int precision = 3) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v.get<double>();
  return s.str();
}

void print_table(const nlohmann::json& j) {
  std::cout << "compare " << j["scene"].get<std::string>() << "\n";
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
  }
  check_output_dir(o.out_dir);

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

  nlohmann::json j;
  j["scene"] = scene.name;
  j["plants"] = plants;
  for (const auto& name : plants) j["runs"][name] = run_json(results.at(name).summary);
  j["pairs"] = nlohmann::json::array();
  const bool has_bullet = results.count("bullet") > 0;
  for (size_t a = 0; a < plants.size(); ++a) {
    if (has_bullet) {
      if (plants[a] != "bullet") j["pairs"].push_back(pair_json(plants[a], results.at(plants[a]), "bullet", results.at("bullet")));
    } else {
      for (size_t b = a + 1; b < plants.size(); ++b)
        j["pairs"].push_back(pair_json(plants[a], results.at(plants[a]), plants[b], results.at(plants[b])));
    }
  }
  if (has_bullet) j["bullet"] = bullet_json(results.at("bullet"));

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
