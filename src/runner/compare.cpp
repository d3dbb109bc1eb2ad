#include "runner/compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "model/angle.hpp"

namespace trike {

namespace {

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
    const double dh = wrap_to_pi(ra.state.heading_rad - rb.state.heading_rad);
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

}  // namespace

nlohmann::json compare_json(const std::string& scene_name, const std::vector<std::string>& plants,
                            const std::map<std::string, RunResult>& results, const std::vector<std::string>& laws) {
  nlohmann::json j;
  j["scene"] = scene_name;
  j["plants"] = plants;
  if (!laws.empty()) j["laws"] = laws;
  for (const auto& name : plants) j["runs"][name] = run_json(results.at(name).summary);
  j["pairs"] = nlohmann::json::array();
  j["bullet_runs"] = nlohmann::json::object();
  // One group of runs per law (all runs, Bullet's named "bullet", without laws).
  std::vector<std::string> suffixes = {""};
  if (!laws.empty()) {
    suffixes.clear();
    for (const auto& law : laws) suffixes.push_back("-" + law);
  }
  for (const std::string& suffix : suffixes) {
    std::vector<std::string> runs;
    for (const auto& name : plants)
      if (suffix.empty() || (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0))
        runs.push_back(name);
    const std::string bullet = "bullet" + suffix;
    const bool has_bullet = results.count(bullet) > 0 && std::find(runs.begin(), runs.end(), bullet) != runs.end();
    for (size_t a = 0; a < runs.size(); ++a) {
      if (has_bullet) {
        if (runs[a] != bullet) j["pairs"].push_back(pair_json(runs[a], results.at(runs[a]), bullet, results.at(bullet)));
      } else {
        for (size_t b = a + 1; b < runs.size(); ++b)
          j["pairs"].push_back(pair_json(runs[a], results.at(runs[a]), runs[b], results.at(runs[b])));
      }
    }
    if (has_bullet) j["bullet_runs"][bullet] = bullet_json(results.at(bullet));
  }
  if (j["bullet_runs"].size() == 1) j["bullet"] = j["bullet_runs"].begin().value();
  return j;
}

}  // namespace trike
