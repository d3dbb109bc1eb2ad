#include "runner/compare.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace

nlohmann::json compare_json(const std::string& scene_name, const std::vector<std::string>& plants,
                            const std::map<std::string, RunResult>& results) {
  nlohmann::json j;
  j["scene"] = scene_name;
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
  return j;
}

}  // namespace trike
