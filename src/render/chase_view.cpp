#include "render/chase_view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/planar_shapes.hpp"
#include "model/tricycle_params.hpp"
#include "render/style.hpp"

namespace trike::render {
namespace {

using Eigen::Matrix4f;
using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;
constexpr float kPi = std::numbers::pi_v<float>;

// Drawn sizes of parts the parameters do not fix, metres.
constexpr double kRearWheelWidth_m = 0.035, kFrontWheelWidth_m = 0.03;
constexpr double kFrameHeight_m = 0.16;  // top of the frame above the ground
constexpr double kCameraBack_m = 2.4, kCameraUp_m = 1.35, kTargetHeight_m = 0.12;
const Vector4f kSky(0.87f, 0.90f, 0.93f, 1.0f);

const char* kVertex = R"(#version 330 core
in vec3 a_pos;
in vec3 a_normal;
in vec4 a_color;
uniform mat4 u_view_proj;
uniform mat4 u_model;
out vec3 v_normal;
out vec3 v_world;
out vec4 v_color;
void main() {
  vec4 world = u_model * vec4(a_pos, 1.0);
  v_world = world.xyz;
  v_normal = transpose(inverse(mat3(u_model))) * a_normal;
  v_color = a_color;
  gl_Position = u_view_proj * world;
}
)";

// Wrapped Lambert (faces turned from the light stay readable), then linear
// fog into the sky colour.
const char* kFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
in vec4 v_color;
uniform vec4 u_tint;
uniform vec3 u_eye;
uniform vec4 u_fog;
uniform float u_lit;
uniform float u_grid;
out vec4 frag;
// Ground grid, 1 m lines and darker 5 m lines, anti-aliased by the screen-
// space derivative so that it needs no multisampling and does not shimmer.
float grid_line(vec2 p, float spacing, float half_width_m) {
  vec2 d = abs(fract(p / spacing + 0.5) - 0.5) * spacing;
  vec2 w = fwidth(p);
  vec2 a = 1.0 - smoothstep(vec2(half_width_m) - w * 0.5, vec2(half_width_m) + w, d);
  // Fade lines out where they get thinner than a pixel apart.
  float fade = clamp(1.5 - max(w.x, w.y) / spacing * 6.0, 0.0, 1.0);
  return max(a.x, a.y) * fade;
}
void main() {
  vec4 c = v_color * u_tint;
  if (u_grid > 0.5) {
    c.rgb = mix(c.rgb, vec3(0.80, 0.80, 0.77), grid_line(v_world.xy, 1.0, 0.008));
    c.rgb = mix(c.rgb, vec3(0.66, 0.66, 0.63), grid_line(v_world.xy, 5.0, 0.016));
  }
  vec3 n = normalize(v_normal);
  vec3 l = normalize(vec3(0.45, 0.25, 0.86));
  float shade = mix(1.0, 0.60 + 0.40 * (0.5 + 0.5 * dot(n, l)) + 0.04 * n.z, u_lit);
  float d = length(v_world - u_eye);
  float f = clamp((d - 14.0) / 36.0, 0.0, 1.0);
  frag = vec4(mix(c.rgb * shade, u_fog.rgb, f), c.a);
}
)";

std::uint8_t byte(float f) { return static_cast<std::uint8_t>(std::clamp(f, 0.0f, 1.0f) * 255.0f + 0.5f); }

struct Mesh {
  std::vector<Vertex3D> v;
  void add(const Vector3f& p, const Vector3f& n, const Color& c) {
    v.push_back({p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), byte(c.r), byte(c.g), byte(c.b), byte(c.a)});
  }
  void tri(const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& n, const Color& col) {
    add(a, n, col), add(b, n, col), add(c, n, col);
  }
  void quad(const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& d, const Vector3f& n,
            const Color& col) {
    tri(a, b, c, n, col), tri(a, c, d, n, col);
  }
};

// Unit cube [-1, 1]^3, white (tinted at draw time).
void add_box(Mesh& m) {
  const Color w{1, 1, 1, 1};
  for (int axis = 0; axis < 3; ++axis)
    for (float sgn : {-1.0f, 1.0f}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = sgn;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto corner = [&](float a, float b) {
        Vector3f p = n;
        p[u] = a, p[v] = b;
        return p;
      };
      if (sgn > 0)
        m.quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), n, w);
      else
        m.quad(corner(-1, -1), corner(-1, 1), corner(1, 1), corner(1, -1), n, w);
    }
}

// Unit wheel: axis along y, radius 1, half-width 1. Dark tyre; the side
// faces alternate light and dark sectors so that the spin shows.
void add_wheel(Mesh& m) {
  const int n = 32;
  const Color tyre = rgb_hex(0x2B2B2B), light = rgb_hex(0xC8C8C8), dark = rgb_hex(0x555555);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    const Vector3f r0(std::cos(a0), 0, std::sin(a0)), r1(std::cos(a1), 0, std::sin(a1));
    const Vector3f y(0, 1, 0);
    // Tread, smooth-shaded.
    m.add(r0 - y, r0, tyre), m.add(r1 - y, r1, tyre), m.add(r1 + y, r1, tyre);
    m.add(r0 - y, r0, tyre), m.add(r1 + y, r1, tyre), m.add(r0 + y, r0, tyre);
    const Color side = ((i / 4) % 2 == 0) ? light : dark;
    const float rim = 0.72f;
    for (float s : {-1.0f, 1.0f}) {
      const Vector3f c = s * y, nn = s * y;
      // Rim band (tyre) and hub sector (coloured).
      if (s > 0) {
        m.quad(rim * r0 + c, r0 + c, r1 + c, rim * r1 + c, nn, tyre);
        m.tri(c, rim * r0 + c, rim * r1 + c, nn, side);
      } else {
        m.quad(rim * r0 + c, rim * r1 + c, r1 + c, r0 + c, nn, tyre);
        m.tri(c, rim * r1 + c, rim * r0 + c, nn, side);
      }
    }
  }
}

void add_cylinder_z(Mesh& m, const Vector3f& base, float radius, float height, const Color& side, const Color& top) {
  const int n = 48;
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    const Vector3f r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    const Vector3f h(0, 0, height);
    m.add(base + radius * r0, r0, side), m.add(base + radius * r1, r1, side), m.add(base + radius * r1 + h, r1, side);
    m.add(base + radius * r0, r0, side), m.add(base + radius * r1 + h, r1, side), m.add(base + radius * r0 + h, r0, side);
    m.tri(base + h, base + radius * r0 + h, base + radius * r1 + h, Vector3f(0, 0, 1), top);
  }
}

// An upright prism over a counter-clockwise outline, from the ground to
// `height`: one outward-facing quad per edge and a top cap filled piece by
// piece (a fan covers only a convex outline).
void add_prism_z(Mesh& m, const std::vector<Vec2>& outline_m, float height, const Color& side, const Color& top) {
  const Vector3f h(0, 0, height);
  auto at = [](const Vec2& p) { return Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), 0); };
  for (std::size_t i = 0; i < outline_m.size(); ++i) {
    const Vector3f a = at(outline_m[i]), b = at(outline_m[(i + 1) % outline_m.size()]);
    const Vector3f out = Vector3f(b.y() - a.y(), a.x() - b.x(), 0).normalized();  // right of a -> b: outside
    m.quad(a, b, b + h, a + h, out, side);
  }
  for (const geometry::Polygon& piece : geometry::convex_decomposition(geometry::Polygon{outline_m}))
    for (std::size_t i = 1; i + 1 < piece.vertices_m.size(); ++i)
      m.tri(at(piece.vertices_m[0]) + h, at(piece.vertices_m[i]) + h, at(piece.vertices_m[i + 1]) + h,
            Vector3f(0, 0, 1), top);
}

// Flat ribbon on the ground along a polyline (z fixed).
void add_ribbon(Mesh& m, const std::vector<Vector3f>& pts, float width, const Color& c) {
  const Vector3f up(0, 0, 1);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Vector3f d = pts[i + 1] - pts[i];
    if (d.norm() < 1e-6f) d = Vector3f(1, 0, 0);
    const Vector3f side = 0.5f * width * up.cross(d).normalized();
    m.quad(pts[i] - side, pts[i + 1] - side, pts[i + 1] + side, pts[i] + side, up, c);
  }
}

Matrix4f translate(double x, double y, double z) {
  Matrix4f m = Matrix4f::Identity();
  m(0, 3) = static_cast<float>(x), m(1, 3) = static_cast<float>(y), m(2, 3) = static_cast<float>(z);
  return m;
}
Matrix4f rotate(const Vector3f& axis, double angle) {
  Matrix4f m = Matrix4f::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisf(static_cast<float>(angle), axis).toRotationMatrix();
  return m;
}
Matrix4f scale(double x, double y, double z) {
  return Eigen::Vector4f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f).asDiagonal();
}

Matrix4f look_at(const Vector3d& eye, const Vector3d& target) {
  const Vector3f f = (target - eye).normalized().cast<float>();
  const Vector3f s = f.cross(Vector3f(0, 0, 1)).normalized();
  const Vector3f u = s.cross(f);
  Matrix4f m = Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  const Vector3f e = eye.cast<float>();
  m(0, 3) = -s.dot(e), m(1, 3) = -u.dot(e), m(2, 3) = f.dot(e);
  return m;
}

Matrix4f perspective(double fov_deg, double aspect, double near_m, double far_m) {
  const float t = static_cast<float>(1.0 / std::tan(0.5 * fov_deg * std::numbers::pi / 180.0));
  Matrix4f m = Matrix4f::Zero();
  m(0, 0) = t / static_cast<float>(aspect);
  m(1, 1) = t;
  m(2, 2) = static_cast<float>((far_m + near_m) / (near_m - far_m));
  m(2, 3) = static_cast<float>(2 * far_m * near_m / (near_m - far_m));
  m(3, 2) = -1;
  return m;
}

Vector4f v4(const Color& c) { return {c.r, c.g, c.b, c.a}; }

}  // namespace

ChaseCamera chase_camera(const RunTrack& run, double time_s) {
  const auto pose = run.pose_at(time_s);
  // Circular mean of the heading over the last second.
  double sx = 0, sy = 0;
  for (int k = 0; k <= 10; ++k) {
    const double h = run.pose_at(std::max(0.0, time_s - 0.1 * k)).heading_rad;
    sx += std::cos(h), sy += std::sin(h);
  }
  const Vector3d forward(sx, sy, 0);
  const Vector3d dir = forward.norm() > 1e-9 ? Vector3d(forward.normalized())
                                             : Vector3d(std::cos(pose.heading_rad), std::sin(pose.heading_rad), 0);
  ChaseCamera cam;
  cam.target_m = Vector3d(pose.position_m.x(), pose.position_m.y(), kTargetHeight_m);
  cam.eye_m = cam.target_m - kCameraBack_m * dir + Vector3d(0, 0, kCameraUp_m);
  return cam;
}

ChaseView::ChaseView(const std::vector<RunTrack>& runs, int width, int height, const Painter2D& painter,
                     const FontAtlas& font, const GlApi& gl)
    : runs_(runs), width_(width), height_(height), painter_(painter), font_(font), gl_(gl), overlay_(&font) {
  program_ = std::make_unique<ShaderProgram>(gl, kVertex, kFragment,
                                             std::vector<std::string>{"a_pos", "a_normal", "a_color"});
  u_view_proj_ = program_->uniform("u_view_proj");
  u_model_ = program_->uniform("u_model");
  u_tint_ = program_->uniform("u_tint");
  u_eye_ = program_->uniform("u_eye");
  u_fog_ = program_->uniform("u_fog");
  u_lit_ = program_->uniform("u_lit");
  u_grid_ = program_->uniform("u_grid");
  auto make = [&] {
    return std::make_unique<VertexBuffer>(
        gl, sizeof(Vertex3D),
        std::vector<VertexAttribute>{{0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex3D, x)},
                                     {1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex3D, nx)},
                                     {2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex3D, r)}});
  };
  ground_ = make(), objects_ = make(), trails_ = make(), rays_ = make();
  overlay_static_ = painter.make_layer();
  overlay_dynamic_ = painter.make_layer();
  build_meshes();
  build_overlay();
}

ChaseView::~ChaseView() = default;

void ChaseView::build_meshes() {
  const SceneGeometry& scene = runs_.front().scene;
  // Ground: a large plane (the grid is drawn by the shader), influence discs.
  Mesh g;
  Vector3d lo(1e9, 1e9, 0), hi(-1e9, -1e9, 0);
  for (const auto& r : runs_)
    for (const auto& p : r.position_m)
      lo = lo.cwiseMin(Vector3d(p.x(), p.y(), 0)), hi = hi.cwiseMax(Vector3d(p.x(), p.y(), 0));
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(Vector3d(p.x(), p.y(), 0)), hi = hi.cwiseMax(Vector3d(p.x(), p.y(), 0));
  };
  for (const auto& o : scene.obstacles) {
    grow(o.center_m);
    for (const Vec2& v : o.outline_m) grow(v);
  }
  const double margin = 40.0;  // beyond the fog
  const float x0 = static_cast<float>(std::floor(lo.x() - margin)), x1 = static_cast<float>(std::ceil(hi.x() + margin));
  const float y0 = static_cast<float>(std::floor(lo.y() - margin)), y1 = static_cast<float>(std::ceil(hi.y() + margin));
  const Vector3f up(0, 0, 1);
  g.quad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, up, rgb_hex(0xF3F2EC));
  ground_opaque_ = g.v.size();
  for (const auto& o : scene.obstacles) {
    // Influence discs of circles only (as in the top view).
    if (scene.influence_radius_m <= 0 || !o.is_circle()) continue;
    const float r = static_cast<float>(o.radius_m + scene.influence_radius_m);
    const Vector3f c(static_cast<float>(o.center_m.x()), static_cast<float>(o.center_m.y()), 0);
    const int n = 64;
    for (int i = 0; i < n; ++i) {
      const float a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
      g.tri(c, c + r * Vector3f(std::cos(a0), std::sin(a0), 0), c + r * Vector3f(std::cos(a1), std::sin(a1), 0), up,
            rgb_hex(0x8C8C8C, 0.12f));
    }
  }
  ground_->upload(g.v, false);

  Mesh m;
  box_.first = m.v.size();
  add_box(m);
  box_.count = m.v.size() - box_.first;
  wheel_.first = m.v.size();
  add_wheel(m);
  wheel_.count = m.v.size() - wheel_.first;
  obstacles_.first = m.v.size();
  for (const auto& o : scene.obstacles) {
    if (!o.is_circle()) {
      add_prism_z(m, o.outline_m, static_cast<float>(o.height_m), style::kObstacle, style::kObstacle.lighter(0.25f));
      continue;
    }
    add_cylinder_z(m, Vector3f(static_cast<float>(o.center_m.x()), static_cast<float>(o.center_m.y()), 0),
                   static_cast<float>(o.radius_m), static_cast<float>(o.height_m), style::kObstacle,
                   style::kObstacle.lighter(0.25f));
  }
  obstacles_.count = m.v.size() - obstacles_.first;
  objects_->upload(m.v, false);

  // Trails: one ribbon per plant, drawn up to the current row.
  Mesh t;
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const RunTrack& r = runs_[k];
    std::vector<Vector3f> pts;
    std::vector<std::uint32_t> counts(r.t_s.size());
    const std::size_t first = t.v.size();
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
      const Vector3f p(static_cast<float>(r.position_m[i].x()), static_cast<float>(r.position_m[i].y()), 0);
      if (pts.empty() || (p - pts.back()).norm() > 0.02f || i + 1 == r.t_s.size()) pts.push_back(p);
      counts[i] = static_cast<std::uint32_t>(pts.size() > 1 ? 6 * (pts.size() - 1) : 0);
    }
    add_ribbon(t, pts, 0.035f, style::plant_color(r.plant, static_cast<int>(k)));
    trail_parts_.push_back({first, t.v.size() - first});
    trail_count_at_row_.push_back(std::move(counts));
  }
  trails_->upload(t.v, false);
}

void ChaseView::build_overlay() {
  Canvas2D c(&font_);
  const float tick = font_.pixel_size(style::kTick), s = tick / 15.0f;
  const SceneGeometry& scene = runs_.front().scene;
  float x = 0.8f * tick;
  const float y = static_cast<float>(height_) - 1.0f * tick;
  const float box_h = 1.8f * tick;
  float w = 0;
  for (std::size_t k = 0; k < runs_.size(); ++k) w += 2.2f * tick + font_.text_width(style::kTick, runs_[k].plant) + tick;
  c.rect(0.4f * tick, y - box_h + 0.3f * tick, 0.4f * tick + w + 0.4f * tick, y + 0.5f * tick,
         style::kPaper.with_alpha(0.8f));
  for (std::size_t k = 0; k < runs_.size(); ++k) {
    const Color col = style::plant_color(runs_[k].plant, static_cast<int>(k));
    const float cy = y - 0.5f * box_h + 0.4f * tick;
    c.rect(x, cy - 0.45f * tick, x + 1.4f * tick, cy + 0.45f * tick, col);
    c.text_middle(runs_[k].plant, x + 1.9f * tick, cy, style::kTick, style::kInk);
    x += 2.2f * tick + font_.text_width(style::kTick, runs_[k].plant) + tick;
  }
  const std::string title = scene.name.empty() ? std::string("chase view") : scene.name;
  const float tw = font_.text_width(style::kLabel, title);
  c.rect(0.4f * tick, 0.4f * tick, 0.4f * tick + tw + 1.2f * tick, 2.3f * tick, style::kPaper.with_alpha(0.8f));
  c.text(title, x = 1.0f * tick, 1.75f * tick, style::kLabel, style::kInk);
  (void)s;
  painter_.upload(overlay_static_, c, false);
}

void ChaseView::draw_part(const Part& part, const Matrix4f& model, const Vector4f& tint) const {
  gl_.UniformMatrix4fv(u_model_, 1, GL_FALSE, model.data());
  gl_.Uniform4f(u_tint_, tint.x(), tint.y(), tint.z(), tint.w());
  objects_->draw(part.first, part.count);
}

void ChaseView::draw_robot(const RunTrack& run, double time_s, const Vector4f& body_tint) {
  const auto pose = run.pose_at(time_s);
  const TricycleParams& robot = run.scene.robot;
  const double c = robot.rear_axle_to_cm_m, front = robot.cm_to_front_m(), half = robot.half_track_m();
  const double r1 = robot.front_wheel_radius_m, r2 = robot.rear_wheel_radius_m;
  const Vector3f Z(0, 0, 1), Y(0, 1, 0);
  const Matrix4f base = translate(pose.position_m.x(), pose.position_m.y(), 0) * rotate(Z, pose.heading_rad);
  const Vector4f metal(0.62f, 0.63f, 0.66f, 1), white(1, 1, 1, 1);
  // Body plate between the axles, in the plant's colour.
  const double plate_x0 = -c - 0.02, plate_x1 = front - r1 - 0.02;
  draw_part(box_, base * translate(0.5 * (plate_x0 + plate_x1), 0, kFrameHeight_m - 0.02) *
                      scale(0.5 * (plate_x1 - plate_x0), half - kRearWheelWidth_m, 0.02),
            body_tint);
  // Spine to the steering head, rear axle beam.
  draw_part(box_, base * translate(0.5 * (-c + front), 0, kFrameHeight_m + 0.01) * scale(0.5 * (front + c), 0.018, 0.012),
            metal);
  draw_part(box_, base * translate(-c, 0, r2) * scale(0.012, half - 0.5 * kRearWheelWidth_m, 0.012), metal);
  // Steering head and fork, turned by delta.
  draw_part(box_, base * translate(front, 0, kFrameHeight_m + 0.03) * scale(0.016, 0.016, 0.05), metal);
  const Matrix4f fork = base * translate(front, 0, 0) * rotate(Z, pose.steer_rad);
  const double fork_y = 0.5 * kFrontWheelWidth_m + 0.012;
  for (double sy : {-1.0, 1.0})
    draw_part(box_, fork * translate(0, sy * fork_y, 0.5 * (r1 + kFrameHeight_m)) * scale(0.008, 0.006, 0.5 * (kFrameHeight_m - r1) + 0.01),
              metal);
  draw_part(box_, fork * translate(0, 0, kFrameHeight_m) * scale(0.012, fork_y + 0.006, 0.008), metal);
  // Wheels: positive spin angle about the axle (+y) rolls the wheel forward.
  draw_part(wheel_, fork * translate(0, 0, r1) * rotate(Y, pose.wheel_angle_rad[0]) * scale(r1, 0.5 * kFrontWheelWidth_m, r1),
            white);
  draw_part(wheel_, base * translate(-c, half, r2) * rotate(Y, pose.wheel_angle_rad[1]) * scale(r2, 0.5 * kRearWheelWidth_m, r2),
            white);
  draw_part(wheel_, base * translate(-c, -half, r2) * rotate(Y, pose.wheel_angle_rad[2]) * scale(r2, 0.5 * kRearWheelWidth_m, r2),
            white);
}

void ChaseView::draw_rays(const RunTrack& run, double time_s) {
  const std::size_t row = run.row_at(time_s);
  bool sensed_any = false;
  for (const auto& s : run.sensed_m) sensed_any = sensed_any || s.has_value();
  if (!sensed_any) return;
  const auto pose = run.pose_at(time_s);
  const SceneGeometry& scene = run.scene;
  const int rays = run.sensor_rays > 0 ? run.sensor_rays : 24;
  const double range = run.sensor_range_m > 0 ? run.sensor_range_m : 6.0;
  const float z = 0.15f;
  Mesh m;
  const Vector3f up(0, 0, 1);
  const Vector3f o(static_cast<float>(pose.position_m.x()), static_cast<float>(pose.position_m.y()), z);
  // The fan is the sensor's geometry against the scene's obstacles; the
  // highlighted point is the recorded closest point.
  for (int i = 0; i < rays; ++i) {
    const double a = pose.heading_rad + 2 * std::numbers::pi * i / rays;
    const Vec2 d(std::cos(a), std::sin(a));
    double hit = range;
    for (const auto& ob : scene.obstacles) {
      if (!ob.is_circle()) {
        const auto t = geometry::ray_hit_m(geometry::Polygon{ob.outline_m}, pose.position_m, d, range);
        if (t && *t > 0 && *t < hit) hit = *t;
        continue;
      }
      const Vec2 f = pose.position_m - ob.center_m;
      const double b = f.dot(d), cc = f.squaredNorm() - ob.radius_m * ob.radius_m;
      const double disc = b * b - cc;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0 && t < hit) hit = t;
    }
    const bool is_hit = hit < range;
    const Vector3f e(o.x() + static_cast<float>(d.x() * hit), o.y() + static_cast<float>(d.y() * hit), z);
    const Color col = is_hit ? rgb_hex(0xE4572E, 0.95f) : rgb_hex(0x4A90C2, 0.35f);
    m.add(o, up, col), m.add(e, up, col);
  }
  if (run.sensed_m[row]) {
    const Vec2 s = *run.sensed_m[row];
    const Vector3f p(static_cast<float>(s.x()), static_cast<float>(s.y()), z);
    const Color red = style::kSensed;
    m.add(o, up, red), m.add(p, up, red);
    for (int k = 0; k < 3; ++k) {
      Vector3f dz = Vector3f::Zero();
      dz[k] = 0.06f;
      m.add(p - dz, up, red), m.add(p + dz, up, red);
    }
  }
  rays_->upload(m.v, true);
  gl_.Uniform1f(u_lit_, 0.0f);
  gl_.UniformMatrix4fv(u_model_, 1, GL_FALSE, Matrix4f::Identity().eval().data());
  gl_.Uniform4f(u_tint_, 1, 1, 1, 1);
  rays_->draw_all(GL_LINES);
  gl_.Uniform1f(u_lit_, 1.0f);
}

void ChaseView::draw(double time_s) {
  gl_.ClearColor(kSky.x(), kSky.y(), kSky.z(), 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const ChaseCamera cam = chase_camera(runs_.front(), time_s);
  const Matrix4f vp = perspective(cam.vertical_fov_deg, static_cast<double>(width_) / height_, 0.1, 120.0) *
                      look_at(cam.eye_m, cam.target_m);
  program_->use();
  gl_.UniformMatrix4fv(u_view_proj_, 1, GL_FALSE, vp.data());
  gl_.Uniform3f(u_eye_, static_cast<float>(cam.eye_m.x()), static_cast<float>(cam.eye_m.y()),
                static_cast<float>(cam.eye_m.z()));
  gl_.Uniform4f(u_fog_, kSky.x(), kSky.y(), kSky.z(), 1.0f);
  // Ground decals in painter's order, no depth: nothing lies below them.
  // Blending only where something is translucent: it costs a read per sample.
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_BLEND);
  gl_.Uniform1f(u_lit_, 0.0f);
  gl_.UniformMatrix4fv(u_model_, 1, GL_FALSE, Matrix4f::Identity().eval().data());
  gl_.Uniform4f(u_tint_, 1, 1, 1, 1);
  gl_.Uniform1f(u_grid_, 1.0f);
  ground_->draw(0, ground_opaque_);
  gl_.Uniform1f(u_grid_, 0.0f);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ground_->draw(ground_opaque_, ground_->size() - ground_opaque_);
  gl_.Disable(GL_BLEND);
  for (std::size_t k = 0; k < runs_.size(); ++k)
    trails_->draw(trail_parts_[k].first, trail_count_at_row_[k][runs_[k].row_at(time_s)]);

  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.Uniform1f(u_lit_, 1.0f);
  draw_part(obstacles_, Matrix4f::Identity(), Vector4f(1, 1, 1, 1));
  for (std::size_t k = 0; k < runs_.size(); ++k)
    draw_robot(runs_[k], time_s, v4(style::plant_color(runs_[k].plant, static_cast<int>(k))));
  gl_.Enable(GL_BLEND);
  draw_rays(runs_.front(), time_s);

  painter_.begin(width_, height_);
  painter_.draw(overlay_static_);
  overlay_.clear();
  char stamp[48];
  std::snprintf(stamp, sizeof stamp, "t = %.2f s", time_s);
  const float tick = font_.pixel_size(style::kTick);
  const float tw = font_.text_width(style::kLabel, stamp);
  overlay_.rect(width_ - tw - 1.6f * tick, 0.4f * tick, width_ - 0.4f * tick, 2.3f * tick,
                style::kPaper.with_alpha(0.8f));
  overlay_.text(stamp, width_ - 1.0f * tick, 1.75f * tick, style::kLabel, style::kInk, Align::Right);
  painter_.upload(overlay_dynamic_, overlay_, true);
  painter_.draw(overlay_dynamic_);
}

}  // namespace trike::render
