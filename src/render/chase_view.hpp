#pragma once
// A perspective view that follows the robot: ground grid, obstacles (circles
// as cylinders, other shapes as prisms over their outline, each to its
// height), each plant's tricycle of the run's [robot] (frame, steering fork,
// three spinning wheels) posed from the recorded state, the range-sensor ray
// fan with the hits highlighted, and the trail behind.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "render/canvas2d.hpp"
#include "render/gl_resources.hpp"
#include "render/painter2d.hpp"
#include "render/run_data.hpp"

namespace trike::render {

struct Vertex3D {
  float x, y, z;
  float nx, ny, nz;
  std::uint8_t r, g, b, a;
};

struct ChaseCamera {
  Eigen::Vector3d eye_m, target_m;
  double vertical_fov_deg = 50.0;
};

// The camera that follows `run` at `time_s`: behind and above the robot,
// looking at its centre of mass, turning with the heading averaged over the
// last second so that steering corrections do not shake the picture.
ChaseCamera chase_camera(const RunTrack& run, double time_s);

class ChaseView {
 public:
  ChaseView(const std::vector<RunTrack>& runs, int width, int height, const Painter2D& painter,
            const FontAtlas& font, const GlApi& gl);
  ~ChaseView();
  void draw(double time_s);

 private:
  struct Part {
    std::size_t first, count;
  };
  const std::vector<RunTrack>& runs_;
  int width_, height_;
  const Painter2D& painter_;
  const FontAtlas& font_;
  const GlApi& gl_;
  std::unique_ptr<ShaderProgram> program_;
  GLint u_view_proj_ = -1, u_model_ = -1, u_tint_ = -1, u_eye_ = -1, u_fog_ = -1, u_lit_ = -1, u_grid_ = -1;
  std::unique_ptr<VertexBuffer> ground_, objects_, trails_, rays_;
  Layer2D overlay_static_, overlay_dynamic_;
  Part box_{}, wheel_{}, obstacles_{};
  std::size_t ground_opaque_ = 0;  // ground plane and grid; influence discs follow
  std::vector<Part> trail_parts_;
  std::vector<std::vector<std::uint32_t>> trail_count_at_row_;
  Canvas2D overlay_;

  void build_meshes();
  void build_overlay();
  void draw_robot(const RunTrack& run, double time_s, const Eigen::Vector4f& tint);
  void draw_rays(const RunTrack& run, double time_s);
  void draw_part(const Part& part, const Eigen::Matrix4f& model, const Eigen::Vector4f& tint) const;
};

}  // namespace trike::render
