#pragma once
// The thesis's figure view (Figs. 5.1, 5.4-5.7): the scene seen from above on
// a metric grid with labelled axes T and Q, obstacles filled with their
// influence radius r_b drawn faintly, start I and goal D, each plant's path
// in its own colour with a legend, the sensed obstacle points as small dots
// and the robot's footprint at regular intervals.

#include <memory>
#include <vector>

#include "render/canvas2d.hpp"
#include "render/gl_resources.hpp"
#include "render/painter2d.hpp"
#include "render/run_data.hpp"

namespace trike::render {

// Where things land on the image; exposed so that tests can probe pixels.
struct TopLayout {
  int width = 0, height = 0;
  float plot_x0 = 0, plot_y0 = 0, plot_x1 = 0, plot_y1 = 0;  // plot area, pixels
  double world_x0 = 0, world_y0 = 0;                         // world at the plot's bottom-left corner, m
  double px_per_m = 1;
  double tick_step_m = 1;
  float legend_x0 = 0, legend_y0 = 0, legend_x1 = 0, legend_y1 = 0;
  std::vector<P2> legend_swatch;  // centre of each plant's legend line
  P2 to_px(const Vec2& world_m) const {
    return {static_cast<float>(plot_x0 + (world_m.x() - world_x0) * px_per_m),
            static_cast<float>(plot_y1 - (world_m.y() - world_y0) * px_per_m)};
  }
};

TopLayout compute_top_layout(const std::vector<RunTrack>& runs, int width, int height, const FontAtlas& font);

class TopView {
 public:
  // samples: those of the targets draw() will be given.
  TopView(const std::vector<RunTrack>& runs, int width, int height, int samples, const Painter2D& painter,
          const FontAtlas& font, const GlApi& gl);
  // Draws the frame at `time_s` into `target` (width x height, `samples`).
  void draw(double time_s, const RenderTarget& target);
  const TopLayout& layout() const { return layout_; }

 private:
  struct Timeline {                      // one plant's growing geometry
    std::size_t first = 0;               // first vertex in the timeline buffer
    std::vector<std::uint32_t> count_at_row;  // vertices drawn once row i is reached
  };
  const std::vector<RunTrack>& runs_;
  const Painter2D& painter_;
  const FontAtlas& font_;
  const GlApi& gl_;
  TopLayout layout_;
  double footprint_interval_s_ = 1.0;
  // Everything under the paths that never changes (paper, grid, obstacles,
  // tick labels) is drawn once here and copied into each frame.
  std::unique_ptr<RenderTarget> background_;
  // The background plus everything that only accumulates with time (past
  // footprints, paths, sensed dots) up to history_time_s_. Frames moving
  // forward add only what is new, so a frame's cost does not grow with the
  // length of the run; a frame earlier than the last one starts over.
  std::unique_ptr<RenderTarget> history_;
  double history_time_s_ = -1.0;
  std::vector<std::size_t> history_path_, history_dots_;  // per plant: vertices drawn
  std::vector<std::size_t> history_footprints_; // per plant: footprints drawn
  Layer2D over_, timeline_, dynamic_under_, dynamic_over_;
  void advance_history(double time_s);
  std::vector<Timeline> paths_, dots_;
  Canvas2D canvas_;

  void build_static();
  void build_timelines();
  void footprint(Canvas2D& c, const TricycleParams& robot, const Vec2& position_m, double heading_rad,
                 double steer_rad, Color color, bool current) const;
};

}  // namespace trike::render
