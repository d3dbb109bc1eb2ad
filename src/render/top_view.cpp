#include "render/top_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/planar_shapes.hpp"
#include "model/tricycle_params.hpp"
#include "render/style.hpp"

namespace trike::render {
namespace {

using namespace style;

// Smallest of {1, 2, 5} x 10^k that is >= x.
double nice_ceil(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= x * (1 - 1e-9)) return m * p;
  return 10 * p;
}

std::string tick_label(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  std::string s = buf;
  if (s[0] == '-') s = "\u2212" + s.substr(1);  // a real minus sign, as typeset figures use
  return s;
}

std::string legend_label(const RunTrack& r) {
  return r.outcome.empty() ? r.plant : r.plant + " (" + r.outcome + ")";
}

bool any_sensed(const std::vector<RunTrack>& runs) {
  for (const auto& r : runs)
    for (const auto& s : r.sensed_m)
      if (s) return true;
  return false;
}

}  // namespace

TopLayout compute_top_layout(const std::vector<RunTrack>& runs, int width, int height, const FontAtlas& font) {
  TopLayout L;
  L.width = width;
  L.height = height;
  const float tick = font.pixel_size(kTick), title = font.pixel_size(kTitle);

  // World extent: scene and every path, with room for the robot's footprint.
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto grow = [&](const Vec2& p, double r) {
    x0 = std::min(x0, p.x() - r), x1 = std::max(x1, p.x() + r);
    y0 = std::min(y0, p.y() - r), y1 = std::max(y1, p.y() + r);
  };
  const SceneGeometry& scene = runs.front().scene;
  grow(scene.start_position_m, 0.5);
  grow(scene.goal_position_m, 0.5);
  for (const auto& o : scene.obstacles) {
    const double margin = std::min(scene.influence_radius_m, 0.5);
    if (o.is_circle()) grow(o.center_m, o.radius_m + margin);
    for (const Vec2& v : o.outline_m) grow(v, margin);
  }
  for (const auto& r : runs)
    for (const auto& p : r.position_m) grow(p, 0.45);
  const double pad = 0.04 * std::max(x1 - x0, y1 - y0);
  x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;

  // Plot area: room on the left for tick labels, below for labels and the
  // axis name, above for the title.
  const float left = font.text_width(kTick, "\u221200.0") + 0.9f * tick + 8.0f;
  L.plot_x0 = left;
  L.plot_x1 = width - 0.9f * tick;
  L.plot_y0 = 2.1f * title;
  L.plot_y1 = height - 2.9f * tick;
  const double pw = L.plot_x1 - L.plot_x0, ph = L.plot_y1 - L.plot_y0;
  // Equal scale on both axes (metres are metres); the slack goes to margins.
  L.px_per_m = std::min(pw / (x1 - x0), ph / (y1 - y0));
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  L.world_x0 = cx - 0.5 * pw / L.px_per_m;
  L.world_y0 = cy - 0.5 * ph / L.px_per_m;
  L.tick_step_m = nice_ceil(5.2 * tick / L.px_per_m);

  // Legend in the corner of the plot that covers the fewest path points.
  float w = 0;
  for (const auto& r : runs) w = std::max(w, font.text_width(kTick, legend_label(r)));
  if (any_sensed(runs)) w = std::max(w, font.text_width(kTick, "sensed obstacle points"));
  const float row = 1.45f * tick, swatch = 2.0f * tick, padx = 0.7f * tick;
  const int entries = static_cast<int>(runs.size()) + (any_sensed(runs) ? 1 : 0);
  const float lw = padx * 3 + swatch + w, lh = row * entries + 0.7f * tick;
  const float m = 0.6f * tick;
  const P2 corners[4] = {{L.plot_x1 - m - lw, L.plot_y0 + m}, {L.plot_x0 + m, L.plot_y0 + m},
                         {L.plot_x1 - m - lw, L.plot_y1 - m - lh}, {L.plot_x0 + m, L.plot_y1 - m - lh}};
  int best = 0;
  std::size_t best_hits = std::numeric_limits<std::size_t>::max();
  for (int c = 0; c < 4; ++c) {
    std::size_t hits = 0;
    auto inside = [&](P2 p) {
      return p.x >= corners[c].x && p.x <= corners[c].x + lw && p.y >= corners[c].y && p.y <= corners[c].y + lh;
    };
    for (const auto& r : runs)
      for (const auto& p : r.position_m) hits += inside(L.to_px(p));
    for (const auto& o : scene.obstacles) hits += inside(L.to_px(o.center_m)) ? 1000 : 0;
    hits += inside(L.to_px(scene.start_position_m)) ? 1000 : 0;
    hits += inside(L.to_px(scene.goal_position_m)) ? 1000 : 0;
    if (hits < best_hits) best_hits = hits, best = c;
  }
  L.legend_x0 = corners[best].x;
  L.legend_y0 = corners[best].y;
  L.legend_x1 = L.legend_x0 + lw;
  L.legend_y1 = L.legend_y0 + lh;
  for (std::size_t i = 0; i < runs.size(); ++i)
    L.legend_swatch.push_back({L.legend_x0 + padx + 0.5f * swatch, L.legend_y0 + 0.35f * tick + row * (i + 0.5f)});
  return L;
}

TopView::TopView(const std::vector<RunTrack>& runs, int width, int height, int samples, const Painter2D& painter,
                 const FontAtlas& font, const GlApi& gl)
    : runs_(runs), painter_(painter), font_(font), gl_(gl), canvas_(&font) {
  layout_ = compute_top_layout(runs, width, height, font);
  double duration = 0;
  for (const auto& r : runs) duration = std::max(duration, r.duration_s());
  footprint_interval_s_ = nice_ceil(std::max(duration, 1.0) / 14.0);
  background_ = std::make_unique<RenderTarget>(gl, width, height, samples);
  history_ = std::make_unique<RenderTarget>(gl, width, height, samples);
  over_ = painter.make_layer();
  timeline_ = painter.make_layer();
  dynamic_under_ = painter.make_layer();
  dynamic_over_ = painter.make_layer();
  build_static();
  build_timelines();
}

void TopView::build_static() {
  const TopLayout& L = layout_;
  const SceneGeometry& scene = runs_.front().scene;
  const float tick = font_.pixel_size(kTick), s = tick / 15.0f;
  Canvas2D c(&font_);

  // Under the paths: grid, influence zones, obstacles, and the tick labels
  // and titles outside the plot area.
  const double step = L.tick_step_m;
  const double wx1 = L.world_x0 + (L.plot_x1 - L.plot_x0) / L.px_per_m;
  const double wy1 = L.world_y0 + (L.plot_y1 - L.plot_y0) / L.px_per_m;
  // Ticks k * step from the first one in view, counted (not accumulated): far
  // from the origin (1e17 m) v + step == v, and an accumulating loop never
  // ends. At most kMaxTicks per axis, each one larger than the last.
  const auto ticks = [step](double lo, double hi) {
    constexpr int kMaxTicks = 1000;
    std::vector<double> out;
    const double first = std::ceil(lo / step);
    for (int k = 0; k < kMaxTicks && std::isfinite(first); ++k) {
      const double v = (first + k) * step;
      if (!(v <= hi + 1e-9) || (!out.empty() && !(v > out.back()))) break;
      out.push_back(v);
    }
    return out;
  };
  const std::vector<double> xticks = ticks(L.world_x0, wx1), yticks = ticks(L.world_y0, wy1);
  const float grid_w = std::max(1.0f, 1.0f * s);
  for (double v : xticks) {
    const float x = L.to_px({v, 0}).x;
    c.line({x, L.plot_y0}, {x, L.plot_y1}, grid_w, kGrid);
  }
  for (double v : yticks) {
    const float y = L.to_px({0, v}).y;
    c.line({L.plot_x0, y}, {L.plot_x1, y}, grid_w, kGrid);
  }
  // Influence zones of circles only: a polygon's zone (its outline grown by
  // r_b) is not drawn yet.
  for (const auto& o : scene.obstacles) {
    if (scene.influence_radius_m <= 0 || !o.is_circle()) continue;
    const float r = static_cast<float>((o.radius_m + scene.influence_radius_m) * L.px_per_m);
    const P2 p = L.to_px(o.center_m);
    c.disc(p, r, kInfluence);
    std::vector<P2> ring;
    const int n = circle_segments(r);
    for (int i = 0; i <= n; ++i)
      ring.push_back({p.x + r * std::cos(6.2831853f * i / n), p.y + r * std::sin(6.2831853f * i / n)});
    c.dashed(ring, 1.0f * s, 5.0f * s, 4.0f * s, kInfluenceEdge);
  }
  for (const auto& o : scene.obstacles) {
    if (!o.is_circle()) {
      // Filled piece by piece (a triangle fan covers only a convex outline),
      // then edged along the true outline.
      const auto to_px = [&](const std::vector<Vec2>& world) {
        std::vector<P2> px;
        for (const Vec2& v : world) px.push_back(L.to_px(v));
        return px;
      };
      for (const geometry::Polygon& piece : geometry::convex_decomposition(geometry::Polygon{o.outline_m}))
        c.convex(to_px(piece.vertices_m), kObstacle);
      c.polyline(to_px(o.outline_m), 1.2f * s, kObstacleEdge, true);
      continue;
    }
    const float r = static_cast<float>(o.radius_m * L.px_per_m);
    const P2 p = L.to_px(o.center_m);
    c.disc(p, r, kObstacle);
    c.ring(p, r - 0.6f * s, 1.2f * s, kObstacleEdge);
  }
  const float frame_w = 1.3f * s;
  const float tick_len = 0.35f * tick;
  for (double v : xticks) {
    const float x = L.to_px({v, 0}).x;
    c.line({x, L.plot_y1}, {x, L.plot_y1 + tick_len}, frame_w, kFrame);
    c.text(tick_label(v, step), x, L.plot_y1 + tick_len + 1.05f * tick, kTick, kInk, Align::Center);
  }
  for (double v : yticks) {
    const float y = L.to_px({0, v}).y;
    c.line({L.plot_x0 - tick_len, y}, {L.plot_x0, y}, frame_w, kFrame);
    c.text_middle(tick_label(v, step), L.plot_x0 - tick_len - 0.3f * tick, y, kTick, kInk, Align::Right);
  }
  c.text("T (m)", 0.5f * (L.plot_x0 + L.plot_x1), static_cast<float>(L.height) - 0.45f * tick, kLabel, kInk,
         Align::Center);
  c.text("Q (m)", L.plot_x0 - tick_len - 0.3f * tick, L.plot_y0 - 0.55f * tick, kLabel, kInk, Align::Right);
  const std::string title = scene.name.empty() ? std::string("trajectory") : scene.name;
  c.text(title, L.plot_x0, L.plot_y0 - 0.7f * font_.pixel_size(kTitle), kTitle, kInk, Align::Left);
  {
    Layer2D under = painter_.make_layer();
    painter_.upload(under, c, false);
    background_->bind();
    gl_.ClearColor(kPaper.r, kPaper.g, kPaper.b, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    painter_.begin(L.width, L.height);
    painter_.draw(under);
  }

  // Over the paths: frame, markers, legend.
  c.clear();
  c.polyline({{L.plot_x0, L.plot_y0}, {L.plot_x1, L.plot_y0}, {L.plot_x1, L.plot_y1}, {L.plot_x0, L.plot_y1}},
             frame_w, kFrame, true);

  // Start I (filled dot) and goal D (circled cross), labelled as in the thesis.
  const P2 I = L.to_px(scene.start_position_m), D = L.to_px(scene.goal_position_m);
  const float mk = 4.5f * s;
  c.disc(I, mk + 1.5f * s, kPaper);
  c.disc(I, mk, kInk);
  c.disc(D, 1.9f * mk, kPaper.with_alpha(0.8f));
  c.ring(D, 1.5f * mk, 1.6f * s, kInk);
  c.line({D.x - mk, D.y - mk}, {D.x + mk, D.y + mk}, 1.6f * s, kInk);
  c.line({D.x - mk, D.y + mk}, {D.x + mk, D.y - mk}, 1.6f * s, kInk);
  c.text("I", I.x - 2.4f * mk, I.y - 1.8f * mk, kLabel, kInk, Align::Right);
  c.text("D", D.x + 2.0f * mk, D.y - 1.8f * mk, kLabel, kInk);

  c.rect(L.legend_x0, L.legend_y0, L.legend_x1, L.legend_y1, kPaper.with_alpha(0.92f));
  c.polyline({{L.legend_x0, L.legend_y0}, {L.legend_x1, L.legend_y0}, {L.legend_x1, L.legend_y1},
              {L.legend_x0, L.legend_y1}},
             1.0f * s, rgb_hex(0xBBBBBB), true);
  const float swatch = 2.0f * tick, row = 1.45f * tick;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const P2 p = L.legend_swatch[i];
    const Color col = plant_color(runs_[i].plant, static_cast<int>(i));
    c.line({p.x - 0.5f * swatch, p.y}, {p.x + 0.5f * swatch, p.y}, 3.0f * s, col);
    c.text_middle(legend_label(runs_[i]), p.x + 0.5f * swatch + 0.7f * tick, p.y, kTick, kInk);
  }
  if (any_sensed(runs_)) {
    const P2 p{L.legend_x0 + 0.7f * tick + 0.5f * swatch, L.legend_swatch.back().y + row};
    // One plant: red dots; several: each plant's dots in its colour, keyed grey.
    c.disc(p, 2.2f * s, runs_.size() > 1 ? rgb_hex(0x666666) : kSensed);
    c.text_middle(runs_.size() > 1 ? "sensed obstacle points" : "sensed obstacle point", p.x + 0.5f * swatch + 0.7f * tick, p.y, kTick, kInk);
  }
  painter_.upload(over_, c, false);
}

void TopView::build_timelines() {
  const TopLayout& L = layout_;
  const float s = font_.pixel_size(kTick) / 15.0f;
  Canvas2D c(&font_);
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const RunTrack& r = runs_[k];
    const Color col = plant_color(r.plant, static_cast<int>(k));
    // Path: points closer than a pixel add vertices but nothing visible.
    std::vector<P2> pts;
    std::vector<std::size_t> kept_at_row(r.t_s.size());
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      const P2 p = L.to_px(r.position_m[i]);
      if (pts.empty() || std::hypot(p.x - pts.back().x, p.y - pts.back().y) >= 1.0f || i + 1 == r.t_s.size())
        pts.push_back(p);
      kept_at_row[i] = pts.size();
    }
    Timeline path;
    path.first = c.vertices().size();
    c.polyline(pts, 2.2f * s, col);
    // Every segment of a polyline emits the same number of vertices.
    const std::size_t per_segment = pts.size() > 1 ? (c.vertices().size() - path.first) / (pts.size() - 1) : 0;
    path.count_at_row.resize(r.t_s.size());
    for (std::size_t i = 0; i < r.t_s.size(); ++i)
      path.count_at_row[i] = static_cast<std::uint32_t>(per_segment * (kept_at_row[i] > 0 ? kept_at_row[i] - 1 : 0));
    paths_.push_back(std::move(path));
  }
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const RunTrack& r = runs_[k];
    // Sensed points, thinned to one dot per few pixels.
    Timeline dots;
    dots.first = c.vertices().size();
    dots.count_at_row.resize(r.t_s.size());
    std::vector<P2> placed;
    const Color col = runs_.size() > 1 ? plant_color(r.plant, static_cast<int>(k)) : kSensed;
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      if (r.sensed_m[i]) {
        const P2 p = L.to_px(*r.sensed_m[i]);
        bool near = false;
        for (auto it = placed.rbegin(); it != placed.rend() && it - placed.rbegin() < 64; ++it)
          if (std::hypot(p.x - it->x, p.y - it->y) < 3.5f * s) near = true;
        if (!near) {
          placed.push_back(p);
          c.disc(p, 2.0f * s, col, 10);
        }
      }
      dots.count_at_row[i] = static_cast<std::uint32_t>(c.vertices().size() - dots.first);
    }
    dots_.push_back(std::move(dots));
  }
  painter_.upload(timeline_, c, false);
}

void TopView::footprint(Canvas2D& c, const TricycleParams& robot, const Vec2& pos, double heading, double steer,
                        Color color, bool current) const {
  const TopLayout& L = layout_;
  const float s = font_.pixel_size(kTick) / 15.0f;
  const double rear = -robot.rear_axle_to_cm_m, front = robot.cm_to_front_m(), half = robot.half_track_m();
  const Eigen::Matrix2d R = body_to_world(heading);
  auto at = [&](double bx, double by) { return L.to_px(pos + R * Vec2(bx, by)); };
  const std::vector<P2> body{at(rear, -half), at(front, -half), at(front, half), at(rear, half)};
  c.convex(body, color.with_alpha(current ? 0.35f : 0.10f));
  c.polyline(body, (current ? 1.8f : 1.0f) * s, color.with_alpha(current ? 1.0f : 0.75f), true);
  // Front wheel as a short bar along its rolling direction (heading + delta).
  const Eigen::Vector2d dir = body_to_world(heading + steer) * Vec2(robot.front_wheel_radius_m, 0);
  const Vec2 hub = pos + R * Vec2(front, 0);
  c.line(L.to_px(hub - dir), L.to_px(hub + dir), (current ? 3.0f : 2.0f) * s, color.with_alpha(current ? 1.0f : 0.75f));
}

void TopView::advance_history(double time_s) {
  const TopLayout& L = layout_;
  if (time_s < history_time_s_ || history_time_s_ < 0) {
    history_->copy_from(*background_);
    history_path_.assign(runs_.size(), 0);
    history_dots_.assign(runs_.size(), 0);
    history_footprints_.assign(runs_.size(), 0);
  }
  history_->bind();
  painter_.begin(L.width, L.height);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(static_cast<GLint>(L.plot_x0), static_cast<GLint>(L.height - L.plot_y1),
              static_cast<GLsizei>(L.plot_x1 - L.plot_x0), static_cast<GLsizei>(L.plot_y1 - L.plot_y0));
  // Footprints at regular intervals, under the paths drawn after them.
  canvas_.clear();
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const RunTrack& r = runs_[k];
    const Color col = plant_color(r.plant, static_cast<int>(k));
    const double until = std::min(time_s, r.duration_s());
    for (std::size_t n = history_footprints_[k];; ++n) {
      const double t = static_cast<double>(n) * footprint_interval_s_;
      if (t >= until - 0.25 * footprint_interval_s_) break;
      const auto p = r.pose_at(t);
      footprint(canvas_, r.scene.robot, p.position_m, p.heading_rad, p.steer_rad, col, false);
      history_footprints_[k] = n + 1;
    }
  }
  if (!canvas_.vertices().empty()) {
    painter_.upload(dynamic_under_, canvas_, true);
    painter_.draw(dynamic_under_);
  }
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const std::size_t row = runs_[k].row_at(time_s);
    const std::size_t path = paths_[k].count_at_row[row], dots = dots_[k].count_at_row[row];
    if (path > history_path_[k])
      painter_.draw_solids(timeline_, paths_[k].first + history_path_[k], path - history_path_[k]);
    if (dots > history_dots_[k])
      painter_.draw_solids(timeline_, dots_[k].first + history_dots_[k], dots - history_dots_[k]);
    history_path_[k] = std::max(history_path_[k], path);
    history_dots_[k] = std::max(history_dots_[k], dots);
  }
  gl_.Disable(GL_SCISSOR_TEST);
  history_time_s_ = time_s;
}

void TopView::draw(double time_s, const RenderTarget& target) {
  const TopLayout& L = layout_;
  advance_history(time_s);
  target.copy_from(*history_);
  painter_.begin(L.width, L.height);

  // The robots now, then frame, markers and legend.
  canvas_.clear();
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const auto p = runs_[k].pose_at(time_s);
    footprint(canvas_, runs_[k].scene.robot, p.position_m, p.heading_rad, p.steer_rad,
              plant_color(runs_[k].plant, static_cast<int>(k)), true);
  }
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "t = %.2f s", time_s);
  canvas_.text(stamp, L.plot_x1, L.plot_y0 - 0.7f * font_.pixel_size(kTitle), kLabel, style::kInk, Align::Right);
  painter_.upload(dynamic_over_, canvas_, true);
  painter_.draw(dynamic_over_);
  painter_.draw(over_);
}

}  // namespace trike::render
