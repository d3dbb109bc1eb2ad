#include "cli/compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "cli/run_support.hpp"
#include "render/renderer.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"

// compare.json, written next to one run directory per plant:
//   "scene", "plants": [names], "runs": {plant: {outcome, reason, reach_time_s,
//   min_clearance_m, path_length_m, final_position_error_m, steps,
//   infeasible_accel_rms_mps2, forward_speed_reversals, stops, heading_turned_rad}},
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
//     acceleration, world frame), "accel_cmd_rms_mps2" (its scale),
//     "accel_residual_vs_feasible_rms_mps2" (realized minus the command's
//     feasible part), "accel_residual_vs_block_b_input_rms_mps2" (realized
//     minus what Block B was given), "contact_G_vs_block_b_feasible_rms_N"
//     (and "..._rear_side_sum_N": G against Block B fed the feasible part)}.
// With --laws L1,L2 every plant but the thesis loop runs every law (runs
// named <plant>-<law>; the thesis loop's v += a dt is the thesis law, so it
// runs that one only, as "thesis-thesis"); "plants" then lists the run names,
// "laws" the laws, pairs are taken within a law, and "bullet_runs" holds the
// "bullet" block of each Bullet run by name ("bullet" itself only when there
// is one Bullet run).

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

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json run_json(const RunSummary& s) {
  return {{"outcome", to_string(s.outcome)},
          {"reason", s.reason ? nlohmann::json(*s.reason) : nlohmann::json()},
          {"reach_time_s", optional_json(s.reach_time_s)},
          {"min_clearance_m", optional_json(s.min_clearance_m)},
          {"path_length_m", s.path_length_m},
          {"final_position_error_m", s.final_position_error_m},
          {"steps", s.steps},
          {"infeasible_accel_rms_mps2", optional_json(s.infeasible_accel_rms_mps2)},
          {"forward_speed_reversals", s.forward_speed_reversals},
          {"stops", s.stops},
          {"heading_turned_rad", s.heading_turned_rad}};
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

// Squared differences of the engine's G from Block B's (per wheel, and with
// the rear side forces summed), accumulated over rows.
struct GDifference {
  double sq = 0.0, side_sq = 0.0;
  int rows = 0;
  void add(const WheelForces& engine, const std::array<Vec2, 3>& block_b) {
    for (size_t w = 0; w < 3; ++w) sq += (engine.friction_N[w] - block_b[w]).squaredNorm() / 3.0;
    side_sq += (engine.friction_N[0] - block_b[0]).squaredNorm() +
               std::pow(engine.friction_N[1].x() - block_b[1].x(), 2) +
               std::pow(engine.friction_N[2].x() - block_b[2].x(), 2) +
               std::pow(engine.friction_N[1].y() + engine.friction_N[2].y() - block_b[1].y() - block_b[2].y(), 2);
    ++rows;
  }
};

nlohmann::json bullet_json(const RunResult& bullet) {
  double max_slip = 0.0, a_sq = 0.0, a_cmd_sq = 0.0, a_feasible_sq = 0.0, a_block_b_sq = 0.0;
  int a_rows = 0;
  GDifference as_run, fed_feasible;
  for (const RunRecord& r : bullet.rows) {
    if (r.extras.empty()) continue;  // the last row: nothing applied
    for (int w = 1; w <= 3; ++w) max_slip = std::max(max_slip, std::abs(extra(r, "slip_lat" + std::to_string(w) + "_mps")));
    if (r.forces) {
      std::array<Vec2, 3> block_b;
      for (int w = 0; w < 3; ++w)
        block_b[static_cast<size_t>(w)] = Vec2(extra(r, "blockb_Gx" + std::to_string(w + 1) + "_N"),
                                               extra(r, "blockb_Gy" + std::to_string(w + 1) + "_N"));
      as_run.add(*r.forces, block_b);
      if (r.block_b_feasible_forces) fed_feasible.add(*r.forces, r.block_b_feasible_forces->friction_N);
    }
    if (r.accel_cmd_world_mps2) {
      const Vec2 real(extra(r, "accel_real_x_mps2"), extra(r, "accel_real_y_mps2"));
      a_sq += (real - *r.accel_cmd_world_mps2).squaredNorm();
      a_cmd_sq += r.accel_cmd_world_mps2->squaredNorm();
      if (r.accel_feasible_world_mps2) a_feasible_sq += (real - *r.accel_feasible_world_mps2).squaredNorm();
      if (r.accel_block_b_world_mps2) a_block_b_sq += (real - *r.accel_block_b_world_mps2).squaredNorm();
      ++a_rows;
    }
  }
  auto rms = [](double sum_sq, int n) { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; };
  return {{"max_lateral_slip_mps", max_slip},
          {"contact_G_vs_block_b_rms_N", rms(as_run.sq, as_run.rows)},
          {"contact_G_vs_block_b_rms_rear_side_sum_N", rms(as_run.side_sq / 3.0, as_run.rows)},
          {"contact_G_vs_block_b_feasible_rms_N", rms(fed_feasible.sq, fed_feasible.rows)},
          {"contact_G_vs_block_b_feasible_rms_rear_side_sum_N", rms(fed_feasible.side_sq / 3.0, fed_feasible.rows)},
          {"accel_residual_rms_mps2", rms(a_sq, a_rows)},
          {"accel_cmd_rms_mps2", rms(a_cmd_sq, a_rows)},
          {"accel_residual_vs_feasible_rms_mps2", rms(a_feasible_sq, a_rows)},
          {"accel_residual_vs_block_b_input_rms_mps2", rms(a_block_b_sq, a_rows)}};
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
  if (!laws.empty() && std::find(laws.begin(), laws.end(), "thesis") == laws.end() &&
      std::all_of(plants.begin(), plants.end(), [](const std::string& p) { return p == "thesis"; }))
    throw InputError("--laws: the thesis loop runs the thesis law only, so --plants thesis with --laws " + o.laws +
                     " runs nothing");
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
        if (plant != "thesis" || law == "thesis") {
          g.runs.push_back(plant + g.suffix);
          g.plants.push_back(plant);
        }
      if (!g.runs.empty()) groups.push_back(g);
    }
  }

  std::map<std::string, RunResult> results;
  std::vector<std::string> run_names;
  for (const Group& g : groups) {
    Scene s = scene;
    if (!g.suffix.empty()) {
      s.law.law = g.suffix == "-curvature" ? ControlLaw::Curvature : ControlLaw::Thesis;
      if (s.law.law == ControlLaw::Curvature) s.law.block_b_accel = BlockBAccel::Command;  // thesis law only
    }
    for (size_t i = 0; i < g.runs.size(); ++i) {
      std::unique_ptr<Plant> plant = make_plant(g.plants[i], s);
      std::unique_ptr<ObstacleSensor> sensor = make_sensor(s);
      ThesisController controller = make_controller(s);
      RunResult result = run_closed_loop(s, *plant, *sensor, controller);
      const std::string dir = (std::filesystem::path(o.out_dir) / g.runs[i]).string();
      write_run_dir(dir, s, result, plant_settings_json(g.plants[i], s));
      results.emplace(g.runs[i], std::move(result));
      run_names.push_back(g.runs[i]);
    }
  }

  nlohmann::json j;
  j["scene"] = scene.name;
  j["plants"] = run_names;
  if (!laws.empty()) j["laws"] = laws;
  for (const auto& name : run_names) j["runs"][name] = run_json(results.at(name).summary);
  j["pairs"] = nlohmann::json::array();
  j["bullet_runs"] = nlohmann::json::object();
  for (const Group& g : groups) {
    const std::string bullet = "bullet" + g.suffix;
    const bool has_bullet = results.count(bullet) > 0;
    for (size_t a = 0; a < g.runs.size(); ++a) {
      if (has_bullet) {
        if (g.runs[a] != bullet)
          j["pairs"].push_back(pair_json(g.runs[a], results.at(g.runs[a]), bullet, results.at(bullet)));
      } else {
        for (size_t b = a + 1; b < g.runs.size(); ++b)
          j["pairs"].push_back(pair_json(g.runs[a], results.at(g.runs[a]), g.runs[b], results.at(g.runs[b])));
      }
    }
    if (has_bullet) j["bullet_runs"][bullet] = bullet_json(results.at(bullet));
  }
  if (j["bullet_runs"].size() == 1) j["bullet"] = j["bullet_runs"].begin().value();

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
  cmd->callback([options] { compare(*options); });
}

}  // namespace trike::cli
