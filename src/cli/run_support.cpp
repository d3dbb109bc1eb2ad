#include "cli/run_support.hpp"

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "recording/output_path.hpp"
#include "scene/input_error.hpp"

namespace trike::cli {

void check_output_dir(const std::string& out_dir, const std::vector<std::string>& inputs) {
  check_output_directory("--out", out_dir);
  for (const char* name : {"trajectory.csv", "summary.json", "scene.toml"})
    check_not_an_input("--out", (std::filesystem::path(out_dir) / name).string(), inputs);
}

std::string one_line_summary(const Scene& scene, const RunSummary& s, const std::string& out_dir) {
  std::ostringstream o;
  o.precision(4);
  o << printable(scene.name) << " on " << s.plant << ": " << to_string(s.outcome);
  // Times to the control period's resolution (10 ms in the thesis scenes).
  const double t = s.reach_time_s ? *s.reach_time_s : s.simulated_time_s;
  o << " at t = " << std::fixed << std::setprecision(2) << t << std::defaultfloat << std::setprecision(4) << " s";
  o << "; path " << s.path_length_m << " m";
  o << "; final error " << s.final_position_error_m << " m";
  if (s.min_clearance_m) o << "; min clearance " << *s.min_clearance_m << " m";
  o << "; max |tau_1| " << s.max_abs_drive_torque_Nm << " N m";
  o << "; " << s.steps << " steps";
  if (s.reason) o << " (" << *s.reason << ")";
  o << " -> " << printable(out_dir);
  return o.str();
}

CLI::Option* add_plant_option(CLI::App& command, std::string& plant) {
  std::string names;
  for (const auto& n : plant_names()) names += (names.empty() ? "" : "|") + n;
  return command.add_option("--plant", plant, "plant to run: " + names)
      ->check(CLI::IsMember(plant_names()))
      ->capture_default_str();
}

}  // namespace trike::cli
