#include "batch/batch_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "batch/random_obstacles.hpp"
#include "batch/scene_key.hpp"
#include "recording/scene_toml.hpp"
#include "recording/text_format.hpp"
#include "scene/bounded_input.hpp"
#include "scene/scene_loader.hpp"

namespace trike::batch {

namespace {

namespace fs = std::filesystem;

// Source name given to the loader for a resolved run; replaced in its
// messages by the path of the file the run's text is written to.
constexpr const char* kPendingSource = "<resolved scene>";
constexpr const char* kRandomPrefix = "random_obstacles.";

std::string where(const std::string& file, const toml::source_region& r) {
  if (r.begin.line == 0) return file;
  return file + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

[[noreturn]] void fail(const std::string& file, const toml::source_region& r, const std::string& key,
                       const std::string& what) {
  throw InputError(where(file, r) + ": " + key + ": " + what);
}

toml::table parse_toml_file(const std::string& path, const char* what) {
  // A regular file of bounded size (a device named by mistake is never read).
  const std::string text = read_bounded_text_file(path, kMaxInputFileBytes, what);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    if (b.line == 0) throw InputError(path + ": cannot read the " + std::string(what) + ": " + std::string(e.description()));
    throw InputError(path + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
}

// How a value appears in results.csv and in messages.
std::string format_value(const toml::node& n) {
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) return std::isfinite(f->get()) ? format_double(f->get()) : "nan";
  if (auto s = n.as_string()) return s->get();
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + format_value(*a->get(i));
    return out + "]";
  }
  std::ostringstream s;
  if (auto t = n.as_table()) s << *t;
  return s.str();
}

// ---------------------------------------------------------------------------
// Dotted paths: "controller.stiffness_N_per_m", "obstacles[0].radius_m".
struct PathSegment {
  std::string key;
  std::optional<std::size_t> index;  // element of an array of tables
};

std::vector<PathSegment> split_path(const std::string& path) {
  std::vector<PathSegment> segments;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) {
    PathSegment s;
    const auto open = part.find('[');
    if (open != std::string::npos) {
      const auto close = part.find(']', open);
      if (close != part.size() - 1 || close == open + 1) throw std::invalid_argument("bad index in '" + part + "'");
      const std::string digits = part.substr(open + 1, close - open - 1);
      // At most 9 digits, so that stoul cannot overflow (no scene has 10^9 obstacles).
      if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        throw std::invalid_argument("bad index in '" + part + "'");
      s.index = std::stoul(digits);
      part = part.substr(0, open);
    }
    if (part.empty()) throw std::invalid_argument("empty key in the path");
    s.key = part;
    segments.push_back(s);
  }
  if (segments.empty()) throw std::invalid_argument("empty path");
  if (segments.back().index) throw std::invalid_argument("the last part names an array element");
  return segments;
}

// Sets `path` in `root` to `value`, creating missing tables. Throws
// std::invalid_argument when the path runs through something that is not a
// table (or not an existing element of an array of tables).
void set_path(toml::table& root, const std::string& path, const toml::node& value) {
  const std::vector<PathSegment> segments = split_path(path);
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    const PathSegment& s = segments[i];
    toml::node* n = t->get(s.key);
    if (!n) {
      if (s.index) throw std::invalid_argument("'" + s.key + "' is not in the base scene, so [" +
                                               std::to_string(*s.index) + "] of it cannot be set");
      t->insert_or_assign(s.key, toml::table{});
      n = t->get(s.key);
    }
    if (s.index) {
      toml::array* a = n->as_array();
      if (!a) throw std::invalid_argument("'" + s.key + "' is not an array of tables");
      if (*s.index >= a->size())
        throw std::invalid_argument("'" + s.key + "' has " + std::to_string(a->size()) + " elements, so [" +
                                    std::to_string(*s.index) + "] does not exist");
      n = a->get(*s.index);
    }
    t = n->as_table();
    if (!t) throw std::invalid_argument("'" + s.key + "' is not a table");
  }
  value.visit([&](const auto& concrete) { t->insert_or_assign(segments.back().key, concrete); });
}

// ---------------------------------------------------------------------------
// Sweep files.
struct Axis {
  std::string key;
  toml::array values;  // one element per value, in order
  toml::source_region region;
};

bool is_range_table(const toml::table& t) {
  if (!t.contains("from") || !t.contains("to")) return false;
  for (const auto& [k, v] : t)
    if (k != "from" && k != "to" && k != "count" && k != "step") return false;
  return true;
}

double number_of(const std::string& file, const toml::node& n, const std::string& key) {
  if (auto i = n.as_integer()) return static_cast<double>(i->get());
  if (auto f = n.as_floating_point(); f && std::isfinite(f->get())) return f->get();
  fail(file, n.source(), key, "expected a finite number");
}

// {from, to, count} or {from, to, step}; integers stay integers when every
// bound is an integer and every value is integral.
toml::array expand_range(const std::string& file, const toml::table& t, const std::string& key) {
  const double from = number_of(file, *t.get("from"), key + ".from");
  const double to = number_of(file, *t.get("to"), key + ".to");
  const bool has_count = t.contains("count"), has_step = t.contains("step");
  if (has_count == has_step) fail(file, t.source(), key, "a range needs exactly one of count and step");
  bool integral = t.get("from")->is_integer() && t.get("to")->is_integer();
  // to - from must be finite, or every value of the range is inf or nan.
  if (!std::isfinite(to - from))
    fail(file, t.source(), key, "the range from " + format_double(from) + " to " + format_double(to) +
                                    " overflows a double (to - from is infinite)");
  std::vector<double> values;
  if (has_count) {
    const toml::node& c = *t.get("count");
    if (!c.is_integer() || c.as_integer()->get() < 1 || c.as_integer()->get() > 1000000)
      fail(file, c.source(), key + ".count", "expected an integer in [1, 1000000]");
    const long long count = c.as_integer()->get();
    for (long long k = 0; k < count; ++k)
      values.push_back(count == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
  } else {
    const toml::node& s = *t.get("step");
    const double step = number_of(file, s, key + ".step");
    integral = integral && s.is_integer();
    if (!(step != 0.0) || (to - from) * step < 0.0)
      fail(file, s.source(), key + ".step", "expected a non-zero step that goes from 'from' towards 'to'");
    // The 1e-9 relative slack keeps 'to' in the list when (to - from)/step is
    // an integer that round-off brings just below it (0.1 steps).
    const double n = std::floor((to - from) / step * (1.0 + 1e-9) + 1e-9);
    if (n > 1000000) fail(file, s.source(), key + ".step", "the range has more than 1000000 values");
    for (long long k = 0; k <= static_cast<long long>(n); ++k) values.push_back(from + static_cast<double>(k) * step);
  }
  for (double v : values) integral = integral && v == std::floor(v);
  // Integral values are computed in doubles, which hold every integer up to
  // 2^53 exactly; beyond it they are rounded (and beyond 2^63 they do not fit
  // an int64 at all), so such a range is refused rather than wrapped round.
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  if (integral)
    for (double v : values)
      if (std::abs(v) > kExactIntegers)
        fail(file, t.source(), key,
             "an integer range must lie within +-2^53 (9007199254740992), where every value is exact; got " +
                 format_double(v) + " (list such values instead)");
  toml::array out;
  for (double v : values) {
    if (integral)
      out.push_back(static_cast<int64_t>(v));
    else
      out.push_back(v);
  }
  return out;
}

void collect_axes(const std::string& file, const toml::table& table, const std::string& prefix, std::vector<Axis>& axes) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto a = node.as_array()) {
      if (a->empty()) fail(file, node.source(), "axes." + key, "expected at least one value");
      axes.push_back(Axis{key, *a, node.source()});
    } else if (auto t = node.as_table()) {
      if (is_range_table(*t))
        axes.push_back(Axis{key, expand_range(file, *t, "axes." + key), node.source()});
      else
        collect_axes(file, *t, key, axes);
    } else {
      fail(file, node.source(), "axes." + key,
           "expected a list of values [a, b, ...] or a range { from, to, count } / { from, to, step }");
    }
  }
}

// [random_obstacles] after the run's overrides, read into a field.
// `base_obstacles` is the number of obstacles the scene has without the field:
// the two together must stay within the scene limit.
std::string field_count_issue(long long count, std::size_t base_obstacles) {
  if (count < 0 || count > static_cast<long long>(kMaxObstacles))
    return "expected an integer in [0, " + std::to_string(kMaxObstacles) + "] (the scene limit of obstacles), got " +
           std::to_string(count);
  if (static_cast<std::size_t>(count) + base_obstacles > kMaxObstacles)
    return std::to_string(count) + " circles and the base scene's " + std::to_string(base_obstacles) +
           " obstacles make " + std::to_string(static_cast<std::size_t>(count) + base_obstacles) +
           "; the limit is " + std::to_string(kMaxObstacles) + " obstacles";
  return "";
}

RandomObstacleField read_field(const std::string& file, const toml::table& t, const Vec2& start_m, const Vec2& goal_m,
                               std::size_t base_obstacles) {
  const std::string p = "random_obstacles.";
  RandomObstacleField f;
  const toml::node* count = t.get("count");
  if (!count) fail(file, t.source(), "random_obstacles.count", "missing; expected the number of circles");
  if (!count->is_integer() || count->as_integer()->get() < 0 ||
      count->as_integer()->get() > static_cast<int64_t>(kMaxObstacles))
    fail(file, count->source(), p + "count",
         "expected an integer in [0, " + std::to_string(kMaxObstacles) + "] (the scene limit of obstacles), got " +
             format_value(*count));
  if (const std::string issue = field_count_issue(count->as_integer()->get(), base_obstacles); !issue.empty())
    fail(file, count->source(), p + "count", issue);
  f.count = static_cast<int>(count->as_integer()->get());
  auto range = [&](const toml::node* n, const std::string& key, bool positive) -> Range {
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->size() != 2) fail(file, n ? n->source() : t.source(), p + key, "expected [lo, hi]");
    Range r{number_of(file, *a->get(0), p + key + "[0]"), number_of(file, *a->get(1), p + key + "[1]")};
    if (r.lo > r.hi || (positive && !(r.lo > 0.0)))
      fail(file, n->source(), p + key, std::string("expected [lo, hi] with ") + (positive ? "0 < " : "") + "lo <= hi");
    return r;
  };
  f.radius_m = range(t.get("radius_m"), "radius_m", true);
  // The circles are scene obstacles: within the scene's range of lengths and coordinates.
  if (f.radius_m.hi > kMaxCoordinate_m)
    fail(file, t.get("radius_m")->source(), p + "radius_m",
         "expected radii <= " + std::to_string(static_cast<long long>(kMaxCoordinate_m)) + " m (the scene limit)");
  if (const toml::node* k = t.get("keep_out_m")) {
    f.keep_out_m = number_of(file, *k, p + "keep_out_m");
    if (f.keep_out_m < 0.0) fail(file, k->source(), p + "keep_out_m", "expected a distance >= 0");
  }
  if (const toml::node* a = t.get("area")) {
    const toml::table* at = a->as_table();
    if (!at) fail(file, a->source(), p + "area", "expected { x = [lo, hi], y = [lo, hi] }");
    for (const auto& [k, v] : *at)
      if (k != "x" && k != "y")
        fail(file, k.source().begin.line ? k.source() : v.source(), p + "area." + std::string(k.str()),
             "unknown key in random_obstacles.area; did you mean '" +
                 nearest_valid_name(std::string(k.str()), {"x", "y"}) + "'? (valid keys: x, y)");
    f.area_x_m = range(at->get("x"), "area.x", false);
    f.area_y_m = range(at->get("y"), "area.y", false);
    for (const auto& [key, r] : {std::pair<const char*, Range>{"x", f.area_x_m}, {"y", f.area_y_m}})
      if (std::abs(r.lo) > kMaxCoordinate_m || std::abs(r.hi) > kMaxCoordinate_m)
        fail(file, at->get(key)->source(), p + "area." + key,
             "expected coordinates within +-" + std::to_string(static_cast<long long>(kMaxCoordinate_m)) + " m (the scene limit)");
  } else {
    f.area_x_m = Range{std::min(start_m.x(), goal_m.x()), std::max(start_m.x(), goal_m.x())};
    f.area_y_m = Range{std::min(start_m.y(), goal_m.y()), std::max(start_m.y(), goal_m.y())};
  }
  if (const toml::node* s = t.get("seed")) {
    if (!s->is_integer() || s->as_integer()->get() < 0) fail(file, s->source(), p + "seed", "expected an integer >= 0");
    f.seed = static_cast<std::uint64_t>(s->as_integer()->get());
  }
  return f;
}

struct Sweep {
  std::string file;
  std::string base_path;
  toml::table base;
  Scene base_scene;
  std::vector<Axis> axes;                 // sorted by key
  std::optional<toml::table> random;      // [random_obstacles] without seeds/fields
  std::size_t max_obstacles_per_run = 0;  // base obstacles plus the largest random count
};

Sweep read_sweep(const std::string& file) {
  Sweep s;
  s.file = file;
  const toml::table root = parse_toml_file(file, "sweep file");
  for (const auto& [k, v] : root)
    if (k != "base" && k != "axes" && k != "random_obstacles" && k != "expect")
      fail(file, k.source().begin.line ? k.source() : v.source(), std::string(k.str()),
           "unknown key at the top level; did you mean '" +
               nearest_valid_name(std::string(k.str()), {"base", "axes", "random_obstacles", "expect"}) +
               "'? (valid keys: base, axes, random_obstacles, expect)");
  const toml::node* base = root.get("base");
  if (!base || !base->is_string())
    fail(file, base ? base->source() : toml::source_region{}, "base",
         "expected the path of the scene to sweep, relative to the sweep file");
  const fs::path base_rel(base->as_string()->get());
  s.base_path = base_rel.is_absolute() ? base_rel.string() : (fs::path(file).parent_path() / base_rel).lexically_normal().string();
  std::error_code base_ec;
  const fs::file_status base_status = fs::status(s.base_path, base_ec);
  if (base_status.type() == fs::file_type::not_found)
    fail(file, base->source(), "base", "the scene file " + s.base_path + " does not exist");
  if (base_ec)  // a name over 255 bytes, a symlink loop, a permission
    fail(file, base->source(), "base", "cannot open the scene file " + s.base_path + ": " + base_ec.message());
  s.base_scene = load_scene(s.base_path);  // the base must be valid on its own
  s.base = parse_toml_file(s.base_path, "scene file");
  // The base scene's [expect] describes that scene, not the swept ones: a
  // sweep's runs are checked against the sweep's own [expect], if it has one.
  s.base.erase("expect");
  if (const toml::node* e = root.get("expect")) {
    if (!e->is_table()) fail(file, e->source(), "expect", "expected a table (as a scene's [expect])");
    s.base.insert_or_assign("expect", *e->as_table());
  }

  if (const toml::node* a = root.get("axes")) {
    const toml::table* t = a->as_table();
    if (!t) fail(file, a->source(), "axes", "expected a table of dotted scene keys");
    collect_axes(file, *t, "", s.axes);
  }
  if (const toml::node* r = root.get("random_obstacles")) {
    const toml::table* t = r->as_table();
    if (!t) fail(file, r->source(), "random_obstacles", "expected a table");
    const std::vector<std::string> valid = {"count", "radius_m", "keep_out_m", "area", "seed", "seeds", "fields"};
    for (const auto& [k, v] : *t)
      if (std::find(valid.begin(), valid.end(), std::string(k.str())) == valid.end())
        fail(file, k.source().begin.line ? k.source() : v.source(), "random_obstacles." + std::string(k.str()),
             "unknown key in [random_obstacles]; did you mean '" + nearest_valid_name(std::string(k.str()), valid) +
                 "'? (valid keys: count, radius_m, keep_out_m, area, seed, seeds, fields)");
    const toml::node* seeds = t->get("seeds");
    const toml::node* fields = t->get("fields");
    if (seeds && fields) fail(file, fields->source(), "random_obstacles.fields", "give seeds or fields, not both");
    toml::table field = *t;
    field.erase("seeds");
    field.erase("fields");
    if (seeds) {
      const toml::array* a = seeds->as_array();
      if (!a || a->empty()) fail(file, seeds->source(), "random_obstacles.seeds", "expected a list of integers");
      for (const auto& e : *a)
        if (!e.is_integer() || e.as_integer()->get() < 0)
          fail(file, e.source(), "random_obstacles.seeds", "expected integers >= 0");
      s.axes.push_back(Axis{"random_obstacles.seed", *a, seeds->source()});
    } else if (fields) {
      if (!fields->is_integer() || fields->as_integer()->get() < 1 || fields->as_integer()->get() > 1000000)
        fail(file, fields->source(), "random_obstacles.fields", "expected an integer in [1, 1000000]");
      const int64_t first = t->contains("seed") && t->get("seed")->is_integer() ? t->get("seed")->as_integer()->get() : 1;
      // The seeds are first, first + 1, ..., first + fields - 1: none may pass INT64_MAX.
      if (first > std::numeric_limits<int64_t>::max() - (fields->as_integer()->get() - 1))
        fail(file, fields->source(), "random_obstacles.fields",
             "the seeds " + std::to_string(first) + " + 0 .. " + std::to_string(fields->as_integer()->get() - 1) +
                 " pass the largest integer, 2^63 - 1; give a smaller seed");
      toml::array a;
      for (int64_t k = 0; k < fields->as_integer()->get(); ++k) a.push_back(first + k);
      s.axes.push_back(Axis{"random_obstacles.seed", a, fields->source()});
    }
    // Checked once as written (the first field), so a malformed table is bad input.
    // (The original table, not the copy: copies lose their source positions.)
    (void)read_field(file, *t, s.base_scene.start_position_m, s.base_scene.goal_position_m,
                     s.base_scene.obstacles.size());
    s.random = field;
  }
  s.max_obstacles_per_run = s.base_scene.obstacles.size();
  if (s.random && s.random->contains("count") && s.random->get("count")->is_integer())
    s.max_obstacles_per_run += static_cast<std::size_t>(s.random->get("count")->as_integer()->get());
  std::sort(s.axes.begin(), s.axes.end(), [](const Axis& a, const Axis& b) { return a.key < b.key; });
  // The run list is the product of the axes' lengths: bounded before any run is resolved.
  std::size_t total_runs = 1;
  for (const Axis& a : s.axes) {
    if (a.values.size() > kMaxBatchRuns / total_runs)
      fail(file, a.region, "axes." + a.key,
           "with this axis's " + std::to_string(a.values.size()) +
               " values the sweep's axes multiply to more runs than the limit of " + std::to_string(kMaxBatchRuns));
    total_runs *= a.values.size();
  }
  for (std::size_t i = 1; i < s.axes.size(); ++i)
    if (s.axes[i].key == s.axes[i - 1].key) fail(file, s.axes[i].region, "axes." + s.axes[i].key, "given twice");

  // Paths must reach a key the loader knows: try each axis's first value on
  // its own, so a misspelt key is bad input rather than N failed runs.
  for (const Axis& axis : s.axes) {
    if (axis.key.rfind(kRandomPrefix, 0) == 0) {
      if (!s.random) fail(file, axis.region, "axes." + axis.key, "the sweep has no [random_obstacles] table");
      // Every count of the axis, with the base's obstacles, within the scene limit.
      if (axis.key == "random_obstacles.count")
        for (const auto& v : axis.values) {
          if (!v.is_integer()) fail(file, axis.region, "axes." + axis.key, "expected integers");
          if (const std::string issue = field_count_issue(v.as_integer()->get(), s.base_scene.obstacles.size());
              !issue.empty())
            fail(file, axis.region, "axes." + axis.key, issue);
          s.max_obstacles_per_run = std::max(
              s.max_obstacles_per_run, s.base_scene.obstacles.size() + static_cast<std::size_t>(v.as_integer()->get()));
        }
      toml::table probe = *s.random;
      try {
        set_path(probe, axis.key.substr(std::string(kRandomPrefix).size()), *axis.values.get(0));
      } catch (const std::invalid_argument& e) {
        fail(file, axis.region, "axes." + axis.key, e.what());
      }
      continue;
    }
    toml::table probe = s.base;
    try {
      set_path(probe, axis.key, *axis.values.get(0));
    } catch (const std::invalid_argument& e) {
      fail(file, axis.region, "axes." + axis.key, std::string("cannot set this key in ") + s.base_path + ": " + e.what());
    }
    std::ostringstream text;
    text << probe;
    try {
      (void)load_scene_from_string(text.str(), kPendingSource);
    } catch (const InputError& e) {
      std::string message = e.what();
      if (message.find("unknown key") != std::string::npos || message.find("expected a table") != std::string::npos) {
        // Drop the loader's "<resolved scene>:L:C: " prefix: that text exists only in memory.
        if (message.rfind(kPendingSource, 0) == 0) {
          const auto colon_space = message.find(": ");
          if (colon_space != std::string::npos) message.erase(0, colon_space + 2);
        }
        fail(file, axis.region, "axes." + axis.key, "not a scene key: " + message);
      }
    }
  }
  return s;
}

// Removes from `table` every key whose value equals the one at the same path
// in `defaults`; sub-tables are pruned recursively and dropped when empty.
// Arrays (obstacles among them) are compared whole.
void prune_defaults(toml::table& table, const toml::table& defaults) {
  for (auto it = table.begin(); it != table.end();) {
    const toml::node* fallback = defaults.get(it->first.str());
    bool drop = false;
    if (fallback) {
      if (toml::table* sub = it->second.as_table(); sub && fallback->is_table()) {
        prune_defaults(*sub, *fallback->as_table());
        drop = sub->empty();
      } else {
        drop = toml::node_view<const toml::node>(it->second) == toml::node_view<const toml::node>(*fallback);
      }
    }
    it = drop ? table.erase(it) : std::next(it);
  }
}

// The run id's hash covers the resolved scene's keys that differ from their
// defaults, so that a new key at its default leaves every existing id (and the
// regression bounds keyed by it) unchanged; name and description are labels.
std::string physics_hash(Scene scene) {
  scene.name.clear();
  scene.description.clear();
  scene.source_path.clear();
  toml::table keys = toml::parse(scene_to_toml(scene));
  static const toml::table defaults = toml::parse(scene_to_toml(Scene{}));
  prune_defaults(keys, defaults);
  std::ostringstream text;
  text << keys;
  return fnv1a_hex(text.str()).substr(0, 8);
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// A run before its id is known.
struct PendingRun {
  std::string label;
  std::vector<std::pair<std::string, std::string>> values;  // axis key -> formatted value
  std::optional<Scene> scene;
  std::string text;   // the TOML that was (or failed to be) loaded
  std::string error;  // loader message with kPendingSource in it
  bool renamed = false;  // sweep runs get "<label>_<id>" as their name
};

// Run `n` of the sweep's product of axes (mixed-radix, last axis fastest).
// Deterministic: the random field comes from the run's seed, so resolving a
// run again gives the same scene, text and error.
PendingRun resolve_sweep_run(const Sweep& sweep, std::size_t n) {
  std::vector<std::size_t> digit(sweep.axes.size(), 0);
  {
    std::size_t rest = n;
    for (std::size_t i = sweep.axes.size(); i-- > 0;) {
      digit[i] = rest % sweep.axes[i].values.size();
      rest /= sweep.axes[i].values.size();
    }
  }
  PendingRun run;
  run.label = sweep.base_scene.name;
  run.renamed = true;
  toml::table table = sweep.base;
  std::optional<toml::table> field = sweep.random;
  for (std::size_t i = 0; i < sweep.axes.size(); ++i)
    run.values.emplace_back(sweep.axes[i].key, format_value(*sweep.axes[i].values.get(digit[i])));
  try {
    for (std::size_t i = 0; i < sweep.axes.size(); ++i) {
      const Axis& axis = sweep.axes[i];
      const toml::node& value = *axis.values.get(digit[i]);
      try {
        if (axis.key.rfind(kRandomPrefix, 0) == 0)
          set_path(*field, axis.key.substr(std::string(kRandomPrefix).size()), value);
        else
          set_path(table, axis.key, value);
      } catch (const std::invalid_argument& e) {
        throw InputError(std::string(kPendingSource) + ": " + axis.key + ": " + e.what());
      }
    }
    if (field) {
      std::ostringstream pre;
      pre << table;
      const Scene without = load_scene_from_string(pre.str(), kPendingSource);
      const RandomObstacleField f = read_field(kPendingSource, *field, without.start_position_m,
                                               without.goal_position_m, without.obstacles.size());
      std::vector<Obstacle> circles;
      try {
        circles = generate_obstacle_field(f, without.start_position_m, without.goal_position_m);
      } catch (const std::runtime_error& e) {
        throw InputError(std::string(kPendingSource) + ": " + e.what());
      }
      if (!table.contains("obstacles")) table.insert_or_assign("obstacles", toml::array{});
      toml::array* obstacles = table.get("obstacles")->as_array();
      if (!obstacles) throw InputError(std::string(kPendingSource) + ": obstacles: expected an array of tables");
      for (const Obstacle& o : circles)
        obstacles->push_back(toml::table{{"center_m", toml::array{o.center_m.x(), o.center_m.y()}},
                                         {"radius_m", o.radius_m}});
    }
    std::ostringstream text;
    text << table << "\n";
    run.text = text.str();
    Scene scene = load_scene_from_string(run.text, kPendingSource);
    scene.source_path = sweep.base_path;
    run.scene = scene;
  } catch (const InputError& e) {
    if (run.text.empty()) {
      std::ostringstream text;
      text << table << "\n";
      run.text = text.str();
    }
    run.error = e.what();
  }
  return run;
}

// The run's resolved scene under its id: sweep runs are renamed
// "<label>_<id>"; a run that failed keeps its text and names the file it is
// written to.
ResolvedRun finish_run(PendingRun p, const std::string& id) {
  ResolvedRun r;
  if (p.scene) {
    if (p.renamed) p.scene->name = p.label + "_" + id;
    r.scene_toml = scene_to_toml(*p.scene);
    r.scene = std::move(p.scene);
  } else {
    r.scene_toml = std::move(p.text);
    r.error = replace_all(p.error, kPendingSource, "runs/" + id + "/scene.toml");
  }
  return r;
}


}  // namespace

struct SweepSource {
  Sweep sweep;
};

namespace {
PendingRun pending_run(const BatchPlan::Recipe& recipe) {
  if (recipe.sweep) return resolve_sweep_run(recipe.sweep->sweep, recipe.position);
  PendingRun run;
  run.scene = *recipe.scene;
  run.label = recipe.scene->name;
  return run;
}
}  // namespace

ResolvedRun BatchPlan::resolve(std::size_t index) const {
  return finish_run(pending_run(recipes.at(index)), runs.at(index).id);
}

void set_scene_key(toml::table& root, const std::string& path, const toml::node& value) {
  set_path(root, path, value);
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  static const char* digits = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = digits[h & 0xF];
  return out;
}

std::vector<SweepAxisPreview> sweep_axes(const std::string& sweep_path) {
  const Sweep s = read_sweep(sweep_path);
  std::vector<SweepAxisPreview> out;
  for (const Axis& a : s.axes) {
    SweepAxisPreview p{a.key, {}};
    for (const auto& v : a.values) p.values.push_back(format_value(v));
    out.push_back(p);
  }
  return out;
}

BatchPlan plan_batch(const std::vector<std::string>& scene_paths, const std::vector<std::string>& sweep_paths) {
  // The run limit counts scene files too, before any of them is read.
  if (scene_paths.size() > kMaxBatchRuns)
    throw InputError("batch: " + std::to_string(scene_paths.size()) + " scene files; the limit is " +
                     std::to_string(kMaxBatchRuns) + " runs in one batch");
  BatchPlan plan;
  std::size_t total_obstacles = 0;  // summed over the batch's runs
  for (const std::string& path : scene_paths) {
    auto scene = std::make_shared<const Scene>(load_scene(path));
    total_obstacles += scene->obstacles.size();
    if (total_obstacles > kMaxBatchObstacles)
      throw InputError(path + ": the batch's scene files hold more than " + std::to_string(kMaxBatchObstacles) +
                       " obstacles in all; the limit is " + std::to_string(kMaxBatchObstacles) +
                       " obstacles summed over the batch's runs");
    plan.recipes.push_back(BatchPlan::Recipe{std::move(scene), nullptr, 0});
  }
  for (const std::string& path : sweep_paths) {
    auto source = std::make_shared<SweepSource>(SweepSource{read_sweep(path)});
    const Sweep& sweep = source->sweep;
    std::size_t sweep_runs = 1;
    for (const Axis& a : sweep.axes) sweep_runs *= a.values.size();  // <= kMaxBatchRuns (read_sweep)
    if (plan.recipes.size() + sweep_runs > kMaxBatchRuns)
      throw InputError(path + ": the batch would have " + std::to_string(plan.recipes.size() + sweep_runs) +
                       " runs with this sweep; the limit is " + std::to_string(kMaxBatchRuns) + " runs");
    // Bounded before any run of the sweep is resolved: at most
    // max_obstacles_per_run (<= kMaxObstacles) each, and sweep_runs <= kMaxBatchRuns.
    total_obstacles += sweep_runs * sweep.max_obstacles_per_run;
    if (total_obstacles > kMaxBatchObstacles)
      throw InputError(path + ": the batch would hold up to " + std::to_string(total_obstacles) +
                       " obstacles summed over its runs (" + std::to_string(sweep_runs) + " runs of up to " +
                       std::to_string(sweep.max_obstacles_per_run) + " with this sweep); the limit is " +
                       std::to_string(kMaxBatchObstacles));
    for (const Axis& a : sweep.axes)
      if (std::find(plan.axis_columns.begin(), plan.axis_columns.end(), a.key) == plan.axis_columns.end())
        plan.axis_columns.push_back(a.key);
    std::shared_ptr<const SweepSource> shared = source;
    for (std::size_t n = 0; n < sweep_runs; ++n) plan.recipes.push_back(BatchPlan::Recipe{nullptr, shared, n});
  }

  // Each run is resolved once here, for its id, and dropped: only one
  // resolved scene is held at a time.
  const std::size_t count = plan.recipes.size();
  const std::size_t width = std::max<std::size_t>(4, std::to_string(count == 0 ? 0 : count - 1).size());
  plan.runs.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    PendingRun p = pending_run(plan.recipes[i]);
    BatchRun run;
    run.index = i;
    run.scene_label = p.label;
    std::string index = std::to_string(i);
    index.insert(0, width - index.size(), '0');
    run.id = index + "-" + (p.scene ? physics_hash(*p.scene) : fnv1a_hex(p.text).substr(0, 8));
    run.values.assign(plan.axis_columns.size(), "");
    for (const auto& [key, value] : p.values) {
      const auto at = std::find(plan.axis_columns.begin(), plan.axis_columns.end(), key) - plan.axis_columns.begin();
      run.values[static_cast<std::size_t>(at)] = value;
    }
    if (p.scene) {
      run.resolves = true;
      run.expected_outcome = p.scene->expect.outcome;
      run.control_periods = p.scene->duration_s / p.scene->control_period_s;
    } else {
      run.error = replace_all(p.error, kPendingSource, "runs/" + run.id + "/scene.toml");
    }
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

}  // namespace trike::batch
