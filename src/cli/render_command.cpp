#include "cli/render_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "recording/output_path.hpp"
#include "render/renderer.hpp"

namespace trike::cli {

namespace {
struct RenderOptionsCli {
  std::string run_dir;
  std::string out;
  std::string view = "top";
  std::string size = "1280x720";
  double fps = 30.0;
  std::string gl = "osmesa";
  std::optional<double> time_s;
};

// A one-line bar redrawn in place, only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar() : enabled_(::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}
  void operator()(int done, int total) {
    if (!enabled_ || total <= 1) return;
    const int width = 30, filled = static_cast<int>(static_cast<long>(width) * done / total);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r[%.*s%.*s] %3d%%  %d/%d frames  %.1f fps", filled, "##############################",
                 width - filled, "..............................", 100 * done / total, done, total,
                 elapsed > 0 ? done / elapsed : 0.0);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

void render(const RenderOptionsCli& o) {
  // Options first, then the runs, then the output: bad input writes nothing.
  render::RenderOptions options;
  options.view = render::parse_view(o.view);
  std::tie(options.width, options.height) = render::parse_size(o.size);
  options.fps = o.fps;
  options.backend = render::parse_backend(o.gl);
  options.time_s = o.time_s;
  render::validate(options);
  check_resolvable("--out", o.out);
  if (render::output_kind(o.out) == render::OutputKind::PngFrames)
    check_output_directory("--out", o.out);
  else
    check_output_file("--out", o.out, /*create_parents=*/false);
  const std::vector<render::RunTrack> runs = render::load_runs(o.run_dir);
  ProgressBar bar;
  const int frames = render::render_to(runs, o.out, options, [&](int done, int total) { bar(done, total); });
  std::cout << "rendered " << frames << (frames == 1 ? " frame" : " frames") << " of " << runs.size()
            << (runs.size() == 1 ? " run" : " runs") << " to " << o.out << std::endl;
}
}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a recorded run (a directory with trajectory.csv and summary.json) or a compare directory\n"
      "(one such directory per plant, overlaid) offscreen: a PNG figure, numbered PNG frames (DIR/),\n"
      "an MP4 or a GIF (both need ffmpeg). Exit 0 when written, 2 on bad input.");
  cmd->add_option("run_dir", options->run_dir, "run directory or compare directory")->required();
  cmd->add_option("--out", options->out, "FILE.png, FILE.mp4, FILE.gif or DIR/ for PNG frames")->required();
  cmd->add_option("--view", options->view, "top (the thesis figure view) or chase (3-D, following the robot)")
      ->capture_default_str();
  cmd->add_option("--size", options->size, "WIDTHxHEIGHT in pixels, both even")->capture_default_str();
  cmd->add_option("--fps", options->fps, "video frames per second of run time")->capture_default_str();
  cmd->add_option("--gl", options->gl, "offscreen OpenGL backend: osmesa or egl")->capture_default_str();
  cmd->add_option("--time", options->time_s, "for a single PNG: the run time drawn, s (default: the end)");
  cmd->callback([options] { render(*options); });
}

}  // namespace trike::cli
