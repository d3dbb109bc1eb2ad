// The offscreen renderer, end to end on the real llvmpipe: synthetic run
// directories in the runner's format are drawn, and pixels, frame counts and
// sizes are checked against what the scene's geometry implies.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "render/font_atlas.hpp"
#include "render/renderer.hpp"
#include "render/style.hpp"
#include "render/video_writer.hpp"
#include "render_fixture.hpp"
#include "scene/input_error.hpp"

namespace {
namespace fs = std::filesystem;
using namespace trike;
using namespace trike::render;
using namespace trike::render_fixture;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info->name();  // "Test/param" for parameterised tests
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = fs::temp_directory_path() / ("trike_render_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// One obstacle off a straight 8 s drive along Q = 1 m.
SyntheticScene straight_scene() {
  SyntheticScene s;
  s.name = "pixel test";
  s.start_x_m = 1, s.start_y_m = 1, s.goal_x_m = 9, s.goal_y_m = 1;
  s.obstacles = {{5.0, 4.0, 1.0}};
  s.influence_radius_m = 0.8;
  return s;
}

Rgb to_rgb(const Color& c) {
  auto b = [](float f) { return static_cast<std::uint8_t>(f * 255.0f + 0.5f); };
  return {b(c.r), b(c.g), b(c.b)};
}

int channel_distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

// Pixel (x, y) rounded to the nearest pixel whose centre is closest.
Rgb pixel(const Image& image, P2 p) { return image.at(static_cast<int>(p.x), static_cast<int>(p.y)); }

// A line a pixel or two wide drawn with 4x multisampling covers whole pixels
// only near its centre line: look for the colour within +-2 px across it.
bool colour_near(const Image& image, P2 p, Rgb want, bool vertical_search) {
  for (int d = -2; d <= 2; ++d) {
    const int x = static_cast<int>(p.x) + (vertical_search ? 0 : d);
    const int y = static_cast<int>(p.y) + (vertical_search ? d : 0);
    // 12/255: the resolve of fully covered pixels is exact up to rounding;
    // partially covered neighbours are far from the colour.
    if (channel_distance(image.at(x, y), want) <= 12) return true;
  }
  return false;
}

std::vector<GlBackend> backends_under_test() { return {GlBackend::OSMesa, GlBackend::Egl}; }

class TopViewPixels : public ::testing::TestWithParam<GlBackend> {};

TEST_P(TopViewPixels, ObstacleBackgroundPathAndLegendWhereTheGeometrySaysTheyAre) {
  const GlBackend backend = GetParam();
  const auto built = available_backends();
  if (std::find(built.begin(), built.end(), backend) == built.end())
    GTEST_SKIP() << backend_name(backend) << " backend not built (EGL headers were not found at configure time)";
  TempDir tmp;
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 8.0, 0.01, straight_line(1.0, 9.0, 1.0, 8.0));
  RenderOptions options;
  options.width = 480, options.height = 320, options.backend = backend;
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = std::make_unique<Renderer>(load_runs(tmp.path() / "run"), options);
  } catch (const RenderError& e) {
    if (backend == GlBackend::Egl) GTEST_SKIP() << "EGL context unavailable on this machine: " << e.what();
    throw;
  }
  const Image& image = renderer->frame(8.0);
  ASSERT_EQ(image.width, 480);
  ASSERT_EQ(image.height, 320);
  const TopLayout& L = *renderer->top_layout();

  // Obstacle fill at its centre, and across its radius (2 px inside the rim
  // line) to the left and right: the plot is metric in both directions.
  const P2 centre = L.to_px({5.0, 4.0});
  const float r_px = static_cast<float>(1.0 * L.px_per_m);
  const Rgb obstacle = to_rgb(style::kObstacle);
  EXPECT_EQ(pixel(image, centre), obstacle);
  EXPECT_LE(channel_distance(pixel(image, {centre.x - r_px + 3, centre.y}), obstacle), 1);
  EXPECT_LE(channel_distance(pixel(image, {centre.x, centre.y + r_px - 3}), obstacle), 1);
  // Beyond the influence radius (1 + 0.8 m) the obstacle colour is gone.
  const float beyond = static_cast<float>(2.0 * L.px_per_m);
  EXPECT_GT(channel_distance(pixel(image, {centre.x + beyond, centre.y}), obstacle), 40);

  // Paper between grid lines, away from the path, the obstacle and the legend.
  const double step = L.tick_step_m;
  const Vec2 empty_world((std::floor(7.6 / step) + 0.5) * step, (std::floor(3.0 / step) + 0.5) * step);
  const P2 empty = L.to_px(empty_world);
  ASSERT_GT((empty_world - Vec2(5.0, 4.0)).norm(), 1.8 + 0.1) << "probe must lie outside the influence zone";
  ASSERT_GT(std::abs(empty_world.y() - 1.0), 0.5) << "probe must lie off the path and footprints";
  ASSERT_FALSE(empty.x >= L.legend_x0 && empty.x <= L.legend_x1 && empty.y >= L.legend_y0 && empty.y <= L.legend_y1);
  EXPECT_EQ(pixel(image, empty), to_rgb(style::kPaper));

  // The straight path along Q = 1 m, at T = 3.5 m.
  const Rgb thesis = to_rgb(style::plant_color("thesis", 0));
  EXPECT_TRUE(colour_near(image, L.to_px({3.5, 1.0}), thesis, true));
  // No path colour half a metre off it.
  EXPECT_FALSE(colour_near(image, L.to_px({3.5, 1.5}), thesis, true));

  // The legend: a box inside the plot with the plant's line swatch.
  ASSERT_EQ(L.legend_swatch.size(), 1u);
  EXPECT_GE(L.legend_x0, L.plot_x0);
  EXPECT_LE(L.legend_x1, L.plot_x1);
  EXPECT_TRUE(colour_near(image, L.legend_swatch[0], thesis, true));
}

INSTANTIATE_TEST_SUITE_P(Backends, TopViewPixels, ::testing::ValuesIn(backends_under_test()),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

// World point `p` is at least `min_px` pixels from every grid line, so that a
// probe there sees a fill, not a line drawn over it.
bool off_grid(const TopLayout& L, const Vec2& p, float min_px) {
  const auto clear = [&](double v) {
    const double d = std::abs(v / L.tick_step_m - std::round(v / L.tick_step_m)) * L.tick_step_m * L.px_per_m;
    return d >= min_px;
  };
  return clear(p.x()) && clear(p.y());
}

bool in_legend(const TopLayout& L, P2 p) {
  return p.x >= L.legend_x0 - 2 && p.x <= L.legend_x1 + 2 && p.y >= L.legend_y0 - 2 && p.y <= L.legend_y1 + 2;
}

// A box and a U-shaped (non-convex) polygon, given clockwise, beside the
// straight drive: each is filled exactly within its outline, the U's notch
// included, which a fan over the whole outline would cover.
TEST(TopViewShapes, BoxAndNonConvexPolygonFillTheirOutlinesOnly) {
  TempDir tmp;
  SyntheticScene scene = straight_scene();
  scene.obstacles.clear();
  scene.outlines = {
      {"box", {{{2.0, 3.5}}, {{4.0, 3.5}}, {{4.0, 4.5}}, {{2.0, 4.5}}}, 0.4},
      {"polygon",
       {{{6.0, 2.5}}, {{6.0, 5.0}}, {{6.7, 5.0}}, {{6.7, 3.2}}, {{7.8, 3.2}}, {{7.8, 5.0}}, {{8.5, 5.0}}, {{8.5, 2.5}}},
       1.0},
  };
  write_synthetic_run(tmp.path() / "run", scene, "thesis", 8.0, 0.01, straight_line(1.0, 9.0, 1.0, 8.0));
  RenderOptions options;
  options.width = 640, options.height = 420;
  Renderer renderer(load_runs(tmp.path() / "run"), options);
  const Image& image = renderer.frame(8.0);
  const TopLayout& L = *renderer.top_layout();
  const Rgb obstacle = to_rgb(style::kObstacle);
  // 4 px from an edge: clear of the 1.2 px edge line (centred on the outline)
  // and its 1 px anti-aliased fringe, on either side.
  const double in = 4.0 / L.px_per_m;
  struct Probe {
    Vec2 at_m;
    bool inside;
  };
  const std::vector<Probe> probes = {
      // Box: inside at each edge, just outside each edge.
      {{2.0 + in, 4.0}, true}, {{4.0 - in, 4.0}, true}, {{3.0, 3.5 + in}, true}, {{3.0, 4.5 - in}, true},
      {{2.0 - in, 4.0}, false}, {{4.0 + in, 4.0}, false}, {{3.0, 3.5 - in}, false}, {{3.0, 4.5 + in}, false},
      // U: both arms, the base, and the notch between the arms.
      {{6.35, 4.6}, true}, {{8.15, 4.6}, true}, {{7.25, 2.5 + in}, true}, {{7.25, 3.2 - in}, true},
      {{6.7 - in, 4.6}, true}, {{7.8 + in, 4.6}, true},
      {{6.7 + in, 4.6}, false}, {{7.8 - in, 4.6}, false}, {{7.25, 4.2}, false}, {{7.25, 3.2 + in}, false},
      {{6.0 - in, 3.5}, false}, {{8.5 + in, 3.5}, false}, {{7.25, 2.5 - in}, false}, {{7.25, 5.0 + in}, false},
  };
  for (const Probe& probe : probes) {
    SCOPED_TRACE(testing::Message() << "probe (" << probe.at_m.x() << ", " << probe.at_m.y() << ") m, "
                                    << (probe.inside ? "inside" : "outside"));
    const P2 p = L.to_px(probe.at_m);
    ASSERT_FALSE(in_legend(L, p));
    // Inside: the opaque fill, drawn over the grid, exact up to rounding (as
    // for the circle above). Outside: paper or a grid line (0xE4 grey), both
    // far from the obstacle grey (0x8C).
    if (probe.inside)
      EXPECT_LE(channel_distance(pixel(image, p), obstacle), 1);
    else
      EXPECT_GT(channel_distance(pixel(image, p), obstacle), 40);
  }
}

// A robot standing still at (2, 1.6) m, heading +T, drawn from the summary's
// scene.robot: with the wheelbase doubled (0.4 -> 0.8 m, c unchanged) its
// footprint reaches 0.4 m ahead of the CM; the default one reaches b - c =
// 0.133 m.
TEST(TopViewRobot, LongerWheelbaseDrawsALongerFootprint) {
  TempDir tmp;
  SyntheticScene scene;
  scene.start_x_m = 1, scene.start_y_m = 1, scene.goal_x_m = 3, scene.goal_y_m = 1;
  const auto still = [](double) { return SyntheticPose{2.0, 1.6, 0.0, 0.0, 0.0}; };
  write_synthetic_run(tmp.path() / "default", scene, "thesis", 2.0, 0.01, still);
  scene.robot = {{"wheelbase_m", 0.8}};
  write_synthetic_run(tmp.path() / "long", scene, "thesis", 2.0, 0.01, still);
  RenderOptions options;
  options.width = 640, options.height = 420;
  Renderer short_renderer(load_runs(tmp.path() / "default"), options);
  Renderer long_renderer(load_runs(tmp.path() / "long"), options);
  const Image& short_image = short_renderer.frame(2.0);
  const Image& long_image = long_renderer.frame(2.0);
  const TopLayout& L = *long_renderer.top_layout();
  // Same scene extent (the path is one point), so the same layout.
  ASSERT_EQ(L.px_per_m, short_renderer.top_layout()->px_per_m);
  ASSERT_EQ(L.world_x0, short_renderer.top_layout()->world_x0);
  // Off the centre line (the front wheel bar), inside the half track 0.15 m.
  const Vec2 body(1.95, 1.70), ahead(2.33, 1.70);
  for (const Vec2& w : {body, ahead}) {
    ASSERT_TRUE(off_grid(L, w, 3.0f));
    ASSERT_FALSE(in_legend(L, L.to_px(w)));
  }
  const Rgb paper = to_rgb(style::kPaper);
  // Both robots cover the body point with the same translucent fill...
  const Rgb fill = pixel(short_image, L.to_px(body));
  EXPECT_GT(channel_distance(fill, paper), 10);
  EXPECT_LE(channel_distance(pixel(long_image, L.to_px(body)), fill), 1);
  // ... and only the longer one reaches 0.33 m ahead of the CM.
  EXPECT_LE(channel_distance(pixel(long_image, L.to_px(ahead)), fill), 1);
  EXPECT_EQ(pixel(short_image, L.to_px(ahead)), paper);
}

TEST(RunData, SceneRobotAndOutlinesAreRead) {
  TempDir tmp;
  SyntheticScene scene = straight_scene();
  scene.outlines = {{"polygon", {{{6.0, 2.5}}, {{6.0, 5.0}}, {{8.5, 5.0}}}, 1.0}};  // clockwise
  scene.robot = {{"wheelbase_m", 0.8}, {"track_width_m", 0.5}};
  write_synthetic_run(tmp.path() / "run", scene, "thesis", 1.0, 0.01, straight_line(1.0, 2.0, 1.0, 1.0));
  const RunTrack run = load_run(tmp.path() / "run");
  ASSERT_EQ(run.scene.obstacles.size(), 2u);
  EXPECT_TRUE(run.scene.obstacles[0].is_circle());
  const ObstacleShape& tri = run.scene.obstacles[1];
  ASSERT_EQ(tri.outline_m.size(), 3u);
  EXPECT_EQ(tri.height_m, 1.0);
  // Stored counter-clockwise: positive shoelace area, 0.5 * 2.5 * 2.5 m^2.
  double twice_area = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec2 a = tri.outline_m[i], b = tri.outline_m[(i + 1) % 3];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_DOUBLE_EQ(0.5 * twice_area, 3.125);
  EXPECT_EQ(run.scene.robot.wheelbase_m, 0.8);
  EXPECT_EQ(run.scene.robot.track_width_m, 0.5);
  EXPECT_EQ(run.scene.robot.front_wheel_radius_m, TricycleParams{}.front_wheel_radius_m);
}

// Robot pixels: the plant's colour (thesis blue, lit), unlike ground, sky and grid.
bool is_robot_blue(Rgb c) { return c.b > 1.6 * c.r + 30 && c.b > c.g + 20; }

void expect_robot_centred(const Image& image) {
  int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1, count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (is_robot_blue(image.at(x, y))) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y), ++count;
      }
  ASSERT_GT(count, 100) << "the robot's body should cover a visible area";
  const int cx = image.width / 2, cy = image.height / 2;
  EXPECT_LE(x0, cx);
  EXPECT_GE(x1, cx);
  EXPECT_LE(y0, cy);
  EXPECT_GE(y1, cy);
  // Whole robot in view, not clipped by an edge.
  EXPECT_GT(x0, 0);
  EXPECT_LT(x1, image.width - 1);
  EXPECT_GT(y0, 0);
  EXPECT_LT(y1, image.height - 1);
  // The centre itself is robot (body, spine or wheel), not ground or sky.
  const Rgb c = image.at(cx, cy);
  EXPECT_GT(channel_distance(c, Rgb{0xF3, 0xF2, 0xEC}), 30);
  EXPECT_GT(channel_distance(c, Rgb{0xDE, 0xE5, 0xED}), 30);
}

TEST(ChaseView, RobotAtAKnownPoseIsInTheImageCentre) {
  TempDir tmp;
  SyntheticScene scene = straight_scene();
  // Two poses: heading +T at (1, 1), and heading +Q at (8, 5) on a circle.
  write_synthetic_run(tmp.path() / "line", scene, "thesis", 8.0, 0.01, straight_line(1.0, 9.0, 1.0, 8.0));
  write_synthetic_run(tmp.path() / "circle", scene, "thesis", 20.0, 0.01, circle_lap(5.0, 5.0, 3.0, 20.0));
  RenderOptions options;
  options.view = ViewKind::Chase;
  options.width = 320, options.height = 240;
  for (const char* run : {"line", "circle"}) {
    SCOPED_TRACE(run);
    Renderer renderer(load_runs(tmp.path() / run), options);
    // At t = 0 no trail has been drawn yet, so every blue pixel is the robot.
    expect_robot_centred(renderer.frame(0.0));
  }
}

bool have_tool(const char* name) {
  const std::string cmd = std::string("command -v ") + name + " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

struct Probe {
  int width = 0, height = 0, frames = 0;
};

Probe ffprobe(const fs::path& file) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=width,height,nb_read_frames -of csv=p=0 '" + file.string() + "'";
  Probe p;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return p;
  if (std::fscanf(pipe, "%d,%d,%d", &p.width, &p.height, &p.frames) != 3) p = {};
  ::pclose(pipe);
  return p;
}

class VideoOutput : public ::testing::TestWithParam<const char*> {};

TEST_P(VideoOutput, HasTheExpectedFrameCountAndSize) {
  if (!find_ffmpeg() || !have_tool("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed (Debian: ffmpeg)";
  TempDir tmp;
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 2.0, 0.01, straight_line(1.0, 3.0, 1.0, 2.0));
  RenderOptions options;
  options.width = 160, options.height = 120, options.fps = 10;
  const fs::path out = tmp.path() / (std::string("run.") + GetParam());
  // 2 s at 10 fps, both ends included: 21 frames.
  EXPECT_EQ(render_to(load_runs(tmp.path() / "run"), out, options), 21);
  const Probe p = ffprobe(out);
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 120);
  EXPECT_EQ(p.frames, 21);
  // No partial or log files left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 2);
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoOutput, ::testing::Values("mp4", "gif"));

// BT.601 limited range in double, from the standard's formula (Rec. ITU-R
// BT.601-7, 8-bit quantisation), independent of the fixed point under test.
std::array<double, 3> bt601(double r, double g, double b) {
  return {16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0,
          128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0,
          128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0};
}

TEST(Yuv420p, MatchesBt601AndFlipsGlRows) {
  // 4x4 RGBA in GL order (row 0 at the bottom): bottom half one colour, top
  // half another, so every 2x2 chroma block is uniform.
  const std::vector<Rgb> colours{{255, 255, 255}, {0, 0, 0},     {255, 0, 0},   {0, 255, 0},
                                 {0, 0, 255},     {128, 64, 32}, {243, 242, 236}, {17, 200, 99}};
  for (std::size_t i = 0; i + 1 < colours.size(); ++i) {
    const Rgb bottom = colours[i], top = colours[i + 1];
    std::vector<std::uint8_t> rgba;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        const Rgb c = y < 2 ? bottom : top;
        rgba.insert(rgba.end(), {c.r, c.g, c.b, 255});
      }
    std::vector<std::uint8_t> yuv;
    yuv420p_from_gl_rgba(rgba.data(), 4, 4, yuv);
    ASSERT_EQ(yuv.size(), 24u);
    const auto want_top = bt601(top.r, top.g, top.b), want_bottom = bt601(bottom.r, bottom.g, bottom.b);
    // Coefficients rounded to 1/256: at most 0.5 + 255 * 3 * 0.5 / 256 ~ 1.5
    // levels off, so within 2 of the exact value.
    for (int x = 0; x < 4; ++x) {
      EXPECT_NEAR(yuv[0 * 4 + x], want_top[0], 2.0) << i;  // image row 0 = GL's top row
      EXPECT_NEAR(yuv[3 * 4 + x], want_bottom[0], 2.0) << i;
    }
    for (int x = 0; x < 2; ++x) {
      EXPECT_NEAR(yuv[16 + x], want_top[1], 2.0) << i;
      EXPECT_NEAR(yuv[16 + 2 + x], want_bottom[1], 2.0) << i;
      EXPECT_NEAR(yuv[20 + x], want_top[2], 2.0) << i;
      EXPECT_NEAR(yuv[20 + 2 + x], want_bottom[2], 2.0) << i;
    }
  }
  // Greys carry no colour at all.
  std::vector<std::uint8_t> grey(4 * 2 * 2, 97), yuv;
  yuv420p_from_gl_rgba(grey.data(), 2, 2, yuv);
  EXPECT_EQ(yuv[4], 128);
  EXPECT_EQ(yuv[5], 128);
}

TEST(PngFrames, OneNumberedPngPerFrame) {
  TempDir tmp;
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 1.0, 0.01, straight_line(1.0, 2.0, 1.0, 1.0));
  RenderOptions options;
  options.width = 128, options.height = 96, options.fps = 5;
  const fs::path dir = tmp.path() / "frames/";
  EXPECT_EQ(render_to(load_runs(tmp.path() / "run"), dir, options), 6);
  for (int k = 0; k < 6; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "frame_00006.png"));
}

TEST(RenderOptions, BadOptionsAreInputErrorsAndWriteNothing) {
  TempDir tmp;
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 1.0, 0.01, straight_line(1.0, 2.0, 1.0, 1.0));
  const auto runs = load_runs(tmp.path() / "run");
  auto expect_rejected = [&](const RenderOptions& o, const fs::path& out, const std::string& needle) {
    try {
      render_to(runs, out, o);
      ADD_FAILURE() << "expected an InputError mentioning " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << out;
  };
  RenderOptions odd;
  odd.width = 321, odd.height = 240;
  expect_rejected(odd, tmp.path() / "odd.png", "even");
  RenderOptions huge;
  huge.width = 8192, huge.height = 4320;
  expect_rejected(huge, tmp.path() / "huge.mp4", "--size");
  expect_rejected(RenderOptions{}, tmp.path() / "movie.avi", "--out");
  expect_rejected(RenderOptions{}, tmp.path() / "no_such_dir" / "a.png", "does not exist");
  EXPECT_THROW(parse_view("side"), InputError);
  EXPECT_THROW(parse_size("640x"), InputError);
  EXPECT_THROW(parse_size("640 x 480"), InputError);
  EXPECT_EQ(parse_size("640x480"), std::make_pair(640, 480));
  EXPECT_THROW(parse_backend("vulkan"), InputError);
}

TEST(TrajectoryTable, EmptyFieldsAreMissingAndBadNumbersNameTheLine) {
  TempDir tmp;
  const fs::path csv = tmp.path() / "trajectory.csv";
  std::ofstream(csv) << "t_s,x_m,sensed_x_m\n0,1.5,\n0.01,1.6,2.25\n";
  const TrajectoryTable t = TrajectoryTable::read_csv(csv);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.column("x_m")[1], 1.6);
  EXPECT_TRUE(std::isnan(t.column("sensed_x_m")[0]));
  EXPECT_DOUBLE_EQ(t.column("sensed_x_m")[1], 2.25);
  EXPECT_THROW(t.column("y_m"), InputError);
  std::ofstream(csv) << "t_s,x_m\n0,1\n0.01,abc\n";
  try {
    TrajectoryTable::read_csv(csv);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x_m"), std::string::npos) << e.what();
  }
}

TEST(RunTrack, WheelAnglesIntegrateTheRecordedRatesWhenNoAnglesAreRecorded) {
  TempDir tmp;
  // 1 m at 0.5 m/s: the rear wheels (r = 0.1 m) turn 10 rad, the front (0.07 m) 1/0.07 rad.
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 2.0, 0.01, straight_line(1.0, 2.0, 1.0, 2.0));
  const RunTrack r = load_run(tmp.path() / "run");
  // Constant rates: the trapezoidal rule is exact up to the CSV's 10 digits.
  EXPECT_NEAR(r.wheel_angle_rad.back()[1], 10.0, 1e-6);
  EXPECT_NEAR(r.wheel_angle_rad.back()[0], 1.0 / 0.07, 1e-6);
}

TEST(CompareFigures, WritesComparePngForEveryPlant) {
  TempDir tmp;
  const SyntheticScene scene = straight_scene();
  write_synthetic_run(tmp.path() / "thesis", scene, "thesis", 4.0, 0.01, straight_line(1.0, 5.0, 1.0, 4.0));
  write_synthetic_run(tmp.path() / "exact", scene, "exact", 4.0, 0.01, straight_line(1.0, 5.0, 2.0, 4.0));
  RenderOptions options;
  options.width = 320, options.height = 240;
  const CompareFigures out = write_compare_figures(tmp.path(), std::nullopt, options);
  EXPECT_EQ(out.figure, tmp.path() / "compare.png");
  EXPECT_TRUE(fs::exists(out.figure));
  EXPECT_FALSE(out.video.has_value());
  // Both plants in the overlay, thesis first.
  const auto runs = load_runs(tmp.path());
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].plant, "thesis");
  EXPECT_EQ(runs[1].plant, "exact");
}


// ---------------------------------------------------------------------------
// What a run directory holds is untrusted: each of these was read without
// end, until memory ran out, or drawn for ever before the limits.

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// A run directory whose trajectory.csv is replaced by `make_csv`.
fs::path run_with_trajectory(const fs::path& root, const std::function<void(const fs::path&)>& make_csv) {
  const fs::path dir = root / "run";
  write_synthetic_run(dir, straight_scene(), "thesis", 1.0, 0.1, straight_line(1.0, 2.0, 1.0, 1.0));
  fs::remove(dir / "trajectory.csv");
  make_csv(dir / "trajectory.csv");
  return dir;
}

TEST(UntrustedRunDirectory, TrajectoryThatIsAFifoOrADeviceIsRefused) {
  TempDir tmp;
  const fs::path fifo = run_with_trajectory(tmp.path() / "fifo", [](const fs::path& p) {
    ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  });
  EXPECT_NE(message_of([&] { load_run(fifo); }).find("not a regular file"), std::string::npos);
  const fs::path zero = run_with_trajectory(tmp.path() / "zero", [](const fs::path& p) {
    fs::create_symlink("/dev/zero", p);
  });
  EXPECT_NE(message_of([&] { load_run(zero); }).find("not a regular file"), std::string::npos);
}

TEST(UntrustedRunDirectory, HugeOrEndlessTrajectoryIsRefusedBeforeItFillsMemory) {
  TempDir tmp;
  // Sparse files: no disk space is used. Beyond the byte limit: refused unread.
  const fs::path huge = run_with_trajectory(tmp.path() / "huge", [](const fs::path& p) {
    std::ofstream(p) << "t_s,x_m,y_m,heading_rad\n";
    fs::resize_file(p, kMaxTrajectoryBytes + 1);
  });
  EXPECT_NE(message_of([&] { load_run(huge); }).find("the limit is " + std::to_string(kMaxTrajectoryBytes)),
            std::string::npos);
  // Within it, 64 MiB of zero bytes without a newline: refused at the line limit.
  const fs::path endless = run_with_trajectory(tmp.path() / "endless", [](const fs::path& p) {
    std::ofstream(p) << "t_s,x_m,y_m,heading_rad\n";
    fs::resize_file(p, 64u << 20);
  });
  EXPECT_NE(message_of([&] { load_run(endless); }).find(":2: the line is longer than the limit"), std::string::npos);
}

TEST(UntrustedRunDirectory, SummaryOutsideTheSceneLimitsIsRefused) {
  TempDir tmp;
  auto with_summary = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    const fs::path dir = tmp.path() / name;
    write_synthetic_run(dir, straight_scene(), "thesis", 1.0, 0.1, straight_line(1.0, 2.0, 1.0, 1.0));
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    edit(j);
    std::ofstream(dir / "summary.json") << j.dump();
    return message_of([&] { load_run(dir); });
  };
  EXPECT_NE(with_summary("obstacles",
                         [](nlohmann::json& j) {
                           nlohmann::json o = j["scene"]["obstacles"][0];
                           j["scene"]["obstacles"] = nlohmann::json::array();
                           for (int k = 0; k < 200000; ++k) j["scene"]["obstacles"].push_back(o);
                         })
                .find("has 200000 entries; the limit is 10000"),
            std::string::npos);
  EXPECT_NE(with_summary("rays", [](nlohmann::json& j) { j["settings"] = {{"sensor", {{"rays", 2e9}}}}; })
                .find("settings.sensor.rays"),
            std::string::npos);
  EXPECT_NE(with_summary("influence", [](nlohmann::json& j) { j["scene"]["influence_radius_m"] = 1e7; })
                .find("scene.influence_radius_m"),
            std::string::npos);
  EXPECT_NE(with_summary("centre", [](nlohmann::json& j) { j["scene"]["obstacles"][0]["center_m"] = {1e200, 0}; })
                .find("scene.obstacles[0].center_m"),
            std::string::npos);
}

TEST(UntrustedRunDirectory, FrameCountIsComputedWithoutOverflowAndCapped) {
  EXPECT_EQ(frames_for(200.0, 30.0), 6001.0);  // both ends included
  EXPECT_EQ(frames_for(0.0, 30.0), 1.0);
  for (const double duration_s : {1e300, 1e6, 1e5})
    EXPECT_NE(message_of([&] { frames_for(duration_s, 30.0); }).find("the limit is 100000 frames"),
              std::string::npos)
        << duration_s;
  // And before any context or file: a PNG sequence of a 1e300 s run writes nothing.
  TempDir tmp;
  write_synthetic_run(tmp.path() / "run", straight_scene(), "thesis", 1.0, 0.5, straight_line(1.0, 2.0, 1.0, 1.0));
  std::ofstream(tmp.path() / "run" / "trajectory.csv", std::ios::app) << "1e300,2,1,0,0,0,0,0,0,0,0,0,0,1"
                                                                         ",0,0,0,0,0,0,0,0,0,0,0,0,0,0,,,\n";
  const auto runs = load_runs(tmp.path() / "run");
  EXPECT_THROW(render_to(runs, tmp.path() / "frames/", RenderOptions{}), InputError);
  EXPECT_FALSE(fs::exists(tmp.path() / "frames"));
}

TEST(UntrustedRunDirectory, TopViewOfCoordinatesNear1e17Ends) {
  // Far from the origin v + step == v: the tick loop used to spin for ever.
  TempDir tmp;
  SyntheticScene scene = straight_scene();
  scene.obstacles.clear();
  write_synthetic_run(tmp.path() / "run", scene, "thesis", 1.0, 0.5, [](double t) {
    return SyntheticPose{1.0 + t, 1e17 + 64.0 * t, 0.0, 0.0, 1.0};
  });
  RenderOptions options;
  options.width = 320, options.height = 240;
  EXPECT_EQ(render_to(load_runs(tmp.path() / "run"), tmp.path() / "far.png", options), 1);
  EXPECT_TRUE(fs::exists(tmp.path() / "far.png"));
}

TEST(FontAtlas, CoversTheTextOfTheTallestFrameThatSizeAllows) {
  // --size allows heights up to 4096 pixels; the atlas used to give up above about 2224.
  for (const int height : {720, 2224, 2226, 3000, 4096})
    EXPECT_NO_THROW(FontAtlas(default_font_path(), style::face_sizes(height))) << height;
}

}  // namespace
