#include "batch/bounds.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "recording/text_format.hpp"
#include "scene/bounded_input.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"

namespace trike::batch {

namespace {

std::optional<double> quantity(const ResultRow& r, const std::string& name) {
  if (name == "reach_time_s") return r.reach_time_s;
  if (name == "min_clearance_m") return r.min_clearance_m;
  if (name == "path_length_m") return r.path_length_m;
  if (name == "max_abs_drive_torque_Nm") return r.max_abs_drive_torque_Nm;
  if (name == "max_position_deviation_from_bullet_m") return r.max_position_deviation_from_bullet_m;
  return std::nullopt;
}

std::string label(const ResultRow& r) { return r.id + " " + r.scene + " on " + r.plant; }

// Rounded outward to 4 significant decimals past the margin, for a readable file.
double round_down(double v) { return std::floor(v * 1e4) / 1e4; }
double round_up(double v) { return std::ceil(v * 1e4) / 1e4; }

}  // namespace

const std::vector<BoundMargin>& bound_margins() {
  // Runs are deterministic, so on one build a batch reproduces its numbers
  // exactly; the margins absorb what another compiler, libm or CPU may change
  // (contracted multiply-adds, vectorised reductions), which chaotic runs
  // (trapped, oscillating near an obstacle) amplify over 200 s. They are
  // small against the changes a physics or controller edit makes: a changed
  // gain moves these metrics by several percent.
  static const std::vector<BoundMargin> margins = {
      {"reach_time_s", 0.01, 0.1, "s"},
      {"min_clearance_m", 0.05, 0.01, "m"},
      {"path_length_m", 0.02, 0.05, "m"},
      {"max_abs_drive_torque_Nm", 0.05, 0.01, "N m"},
      {"max_position_deviation_from_bullet_m", 0.10, 0.02, "m"},
  };
  return margins;
}

std::string bounds_toml(const std::vector<ResultRow>& rows, const std::string& header) {
  std::ostringstream o;
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) o << "# " << line << "\n";
  o << "#\n# Margins (interval = measured -+ (relative * |measured| + absolute)):\n";
  for (const BoundMargin& m : bound_margins())
    o << "#   " << m.quantity << ": " << format_double(m.relative * 100.0) << "% + " << format_double(m.absolute) << " "
      << m.unit << "\n";
  o << "# The outcome must match exactly.\n";
  for (const ResultRow& r : rows) {
    o << "\n[[run]]\n";
    o << "id = " << toml_quoted(r.id) << "\n";
    o << "scene = " << toml_quoted(r.scene) << "\n";
    o << "plant = " << toml_quoted(r.plant) << "\n";
    o << "outcome = " << toml_quoted(r.outcome) << "\n";
    for (const BoundMargin& m : bound_margins()) {
      const std::optional<double> v = quantity(r, m.quantity);
      if (!v) continue;
      const double half = m.relative * std::abs(*v) + m.absolute;
      double lo = round_down(*v - half);
      if (std::string(m.quantity) == "max_position_deviation_from_bullet_m") lo = std::max(0.0, lo);
      o << m.quantity << " = [" << format_toml_float(lo) << ", " << format_toml_float(round_up(*v + half))
        << "]  # measured " << format_double(*v) << "\n";
    }
  }
  return o.str();
}

std::vector<std::string> check_bounds(const std::string& bounds_path, const std::vector<ResultRow>& rows) {
  // A regular file of bounded size, as every TOML input (checked before
  // opening it: opening a FIFO would block).
  const std::string text = read_bounded_text_file(bounds_path, kMaxInputFileBytes, "bounds file");
  toml::table root;
  try {
    root = toml::parse(text, bounds_path);
  } catch (const toml::parse_error& e) {
    throw InputError(bounds_path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const toml::array* runs = root.get_as<toml::array>("run");
  if (!runs) throw InputError(bounds_path + ": expected [[run]] tables");

  struct Bound {
    std::string outcome;
    std::map<std::string, Range> ranges;
    bool seen = false;
    int line = 0;
  };
  std::map<std::pair<std::string, std::string>, Bound> bounds;
  for (const toml::node& n : *runs) {
    const toml::table* t = n.as_table();
    const int line = static_cast<int>(n.source().begin.line);
    const std::string where = bounds_path + ":" + std::to_string(line);
    if (!t) throw InputError(where + ": run: expected a table");
    auto text = [&](const char* key) {
      auto v = t->get_as<std::string>(key);
      if (!v) throw InputError(where + ": run." + key + ": expected a string");
      return v->get();
    };
    Bound b;
    b.line = line;
    const std::string id = text("id"), plant = text("plant");
    b.outcome = text("outcome");
    for (const BoundMargin& m : bound_margins()) {
      const toml::node* r = t->get(m.quantity);
      if (!r) continue;
      const toml::array* a = r->as_array();
      if (!a || a->size() != 2 || !a->get(0)->value<double>() || !a->get(1)->value<double>())
        throw InputError(where + ": run." + m.quantity + ": expected [lo, hi]");
      b.ranges[m.quantity] = Range{*a->get(0)->value<double>(), *a->get(1)->value<double>()};
    }
    if (!bounds.emplace(std::make_pair(id, plant), b).second)
      throw InputError(where + ": run " + id + " on " + plant + " is bounded twice");
  }

  std::vector<std::string> violations;
  for (const ResultRow& r : rows) {
    auto it = bounds.find({r.id, r.plant});
    if (it == bounds.end()) {
      violations.push_back(label(r) + ": no bounds (the run list or a scene changed since they were measured)");
      continue;
    }
    Bound& b = it->second;
    b.seen = true;
    if (r.outcome != b.outcome) violations.push_back(label(r) + ": outcome " + r.outcome + ", bounds say " + b.outcome);
    for (const auto& [name, range] : b.ranges) {
      const std::optional<double> v = quantity(r, name);
      if (!v)
        violations.push_back(label(r) + ": " + name + " has no value, bounds say [" + format_double(range.lo) + ", " +
                             format_double(range.hi) + "]");
      else if (!range.contains(*v))
        violations.push_back(label(r) + ": " + name + " " + format_double(*v) + " outside [" + format_double(range.lo) +
                             ", " + format_double(range.hi) + "]");
    }
  }
  for (const auto& [key, b] : bounds)
    if (!b.seen)
      violations.push_back(key.first + " on " + key.second + ": bounded (" + bounds_path + ":" + std::to_string(b.line) +
                           ") but not in the batch");
  return violations;
}

}  // namespace trike::batch
