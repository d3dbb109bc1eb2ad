#pragma once
// Public face of trike_render: figures and videos of recorded runs. Rendering
// reads run directories (trajectory.csv + summary.json) and never reruns
// physics. A compare directory overlays every plant it holds.
//
//   auto runs = trike::render::load_runs(dir);
//   trike::render::render_to(runs, "out.mp4", {.view = ViewKind::Chase});

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/image.hpp"
#include "render/offscreen_context.hpp"
#include "render/run_data.hpp"
#include "render/top_view.hpp"

namespace trike::render {

enum class ViewKind { Top, Chase };

inline constexpr int kChaseStillSamples = 4;
// Frames of one video or PNG sequence (frame_00000.png .. frame_99999.png):
// 55 min of run time at 30 fps. More is refused as bad input, before any
// context is made or file written.
inline constexpr double kMaxFrames = 100'000;
// Frames at `fps` covering [0, duration_s], both ends included; throws
// InputError naming --fps beyond kMaxFrames.
double frames_for(double duration_s, double fps);

struct RenderOptions {
  ViewKind view = ViewKind::Top;
  int width = 1280, height = 720;  // pixels, both even (yuv420p)
  double fps = 30.0;               // video frames per second of run time
  GlBackend backend = GlBackend::OSMesa;
  // Multisampling per pixel; 0 picks the default: 1 for the top view (its
  // lines and discs carry their own anti-aliased fringes); for the chase view
  // (whose grid is anti-aliased in its shader) kChaseStillSamples for a single
  // PNG and 1 for videos and frame sequences, where llvmpipe's multisampling
  // would cost about three times the frame time.
  int samples = 0;
  std::optional<double> time_s;    // single PNG: the moment drawn (default: the end of the run)
};

// Option parsing and checks; all throw InputError naming the option.
ViewKind parse_view(const std::string& name);
std::pair<int, int> parse_size(const std::string& text);  // "WxH"
void validate(const RenderOptions& options);

enum class OutputKind { Png, PngFrames, Mp4, Gif };
// By extension (.png, .mp4, .gif) or a trailing '/' / existing directory for
// numbered PNG frames. Throws InputError otherwise.
OutputKind output_kind(const std::filesystem::path& out);

// One GL context, one view, one render target: draws frames on demand.
class Renderer {
 public:
  Renderer(std::vector<RunTrack> runs, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The frame at `time_s` of run time; the reference stays valid until the next call.
  const Image& frame(double time_s);
  // The same frame as yuv420p bytes, what x264 encodes (see yuv420p_from_gl_rgba).
  const std::vector<std::uint8_t>& frame_yuv420p(double time_s);
  double duration_s() const { return duration_s_; }
  // Frames of a video at options.fps covering [0, duration], both ends included.
  int frame_count() const;
  double frame_time(int index) const;
  // Pixel layout of the top view (nullptr for other views).
  const TopLayout* top_layout() const;
  const std::vector<RunTrack>& runs() const { return runs_; }
  std::string gl_description() const;

 private:
  void draw(double time_s);  // the frame at time_s into the render target
  struct Impl;
  std::vector<RunTrack> runs_;
  RenderOptions options_;
  double duration_s_ = 0;
  std::unique_ptr<Impl> impl_;
};

using Progress = std::function<void(int done, int total)>;

// Writes `out` (see output_kind) and returns the number of frames written.
// Options, output kind and ffmpeg are checked before anything is created.
int render_to(const std::vector<RunTrack>& runs, const std::filesystem::path& out, const RenderOptions& options,
              const Progress& progress = {});

// For `trike compare`: writes DIR/compare.png (top view of every plant in the
// compare directory) and, when `video` is set, that video as well (its
// extension picks MP4 or GIF; its options.view picks the view).
struct CompareFigures {
  std::filesystem::path figure;
  std::optional<std::filesystem::path> video;
};
CompareFigures write_compare_figures(const std::filesystem::path& compare_dir,
                                     const std::optional<std::filesystem::path>& video = std::nullopt,
                                     const RenderOptions& options = {}, const Progress& progress = {});

}  // namespace trike::render
