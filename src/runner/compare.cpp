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

nlohmann::json pair_json(const std::string& a_name, const RunResult& a, const std::string& b_name, const RunResult& b) {
  const PathDeviation d = path_deviation(path_samples(a.rows), path_samples(b.rows));
  const std::optional<double> reach = reach_time_difference_s(a.summary.reach_time_s, b.summary.reach_time_s);
  return {{"plants", {a_name, b_name}},
          {"aligned_rows", d.aligned_rows},
          {"position_rms_m", d.position_rms_m},
          {"position_max_m", d.position_max_m.value_or(0.0)},
          {"heading_rms_rad", d.heading_rms_rad.value_or(0.0)},
          {"drive_torque_rms_difference_Nm", d.drive_torque_rms_difference_Nm.value_or(0.0)},
          {"reach_time_difference_s", optional_json(reach)}};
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
    if (!r.contact) continue;  // the last row: nothing applied
    for (const Vec2& slip : r.contact->slip_mps) max_slip = std::max(max_slip, std::abs(slip.y()));
    if (r.forces) {
      as_run.add(*r.forces, r.block_b_forces.friction_N);
      if (r.block_b_feasible_forces) fed_feasible.add(*r.forces, r.block_b_feasible_forces->friction_N);
    }
    if (r.accel_cmd_world_mps2) {
      const Vec2& real = r.contact->accel_realized_world_mps2;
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

PathSamples path_samples(const std::vector<RunRecord>& rows) {
  PathSamples p;
  for (auto* column : {&p.t_s, &p.x_m, &p.y_m, &p.heading_rad, &p.drive_torque_Nm}) column->reserve(rows.size());
  for (const RunRecord& r : rows) {
    p.t_s.push_back(r.t_s);
    p.x_m.push_back(r.state.position_m.x());
    p.y_m.push_back(r.state.position_m.y());
    p.heading_rad.push_back(r.state.heading_rad);
    p.drive_torque_Nm.push_back(r.drive_torque_Nm);
  }
  return p;
}

PathDeviation path_deviation(const PathSamples& run, const PathSamples& reference) {
  const std::size_t n_max = std::min(run.t_s.size(), reference.t_s.size());
  // A column enters only when both runs carry it for every row compared.
  const bool headings = run.heading_rad.size() >= n_max && reference.heading_rad.size() >= n_max &&
                        !run.heading_rad.empty() && !reference.heading_rad.empty();
  const bool torques = run.drive_torque_Nm.size() >= n_max && reference.drive_torque_Nm.size() >= n_max &&
                       !run.drive_torque_Nm.empty() && !reference.drive_torque_Nm.empty();
  PathDeviation d;
  double position_sq = 0.0, heading_sq = 0.0, torque_sq = 0.0;
  std::size_t n = 0;
  for (; n < n_max; ++n) {
    if (std::abs(run.t_s[n] - reference.t_s[n]) > kAlignedTimeTolerance_s) break;
    // hypot rather than sqrt(dx^2 + dy^2): no overflow or underflow of the squares.
    const double distance = std::hypot(run.x_m[n] - reference.x_m[n], run.y_m[n] - reference.y_m[n]);
    position_sq += distance * distance;
    d.position_max_m = std::max(d.position_max_m.value_or(0.0), distance);
    d.position_final_m = distance;
    if (headings) {
      const double dh = wrap_to_pi(run.heading_rad[n] - reference.heading_rad[n]);
      heading_sq += dh * dh;
    }
    if (torques) {
      const double dt = run.drive_torque_Nm[n] - reference.drive_torque_Nm[n];
      torque_sq += dt * dt;
    }
  }
  d.aligned_rows = n;
  const double inv_n = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
  d.position_rms_m = std::sqrt(position_sq * inv_n);
  if (headings) d.heading_rms_rad = std::sqrt(heading_sq * inv_n);
  if (torques) d.drive_torque_rms_difference_Nm = std::sqrt(torque_sq * inv_n);
  return d;
}

std::optional<double> reach_time_difference_s(const std::optional<double>& run_s,
                                              const std::optional<double>& reference_s) {
  if (!run_s || !reference_s) return std::nullopt;
  return *run_s - *reference_s;
}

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
