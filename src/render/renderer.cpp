#include "render/renderer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/chase_view.hpp"
#include "render/font_atlas.hpp"
#include "render/gl_resources.hpp"
#include "render/painter2d.hpp"
#include "render/style.hpp"
#include "render/video_writer.hpp"
#include "scene/input_error.hpp"

namespace trike::render {
namespace fs = std::filesystem;

namespace {
constexpr int kMinSide = 64, kMaxSide = 4096;  // beyond 4096 llvmpipe's FBO limits and memory bite
}

ViewKind parse_view(const std::string& name) {
  if (name == "top") return ViewKind::Top;
  if (name == "chase") return ViewKind::Chase;
  throw InputError("--view: unknown view '" + name + "' (expected top or chase)");
}

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  auto number = [&](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), w) ||
      !number(std::string_view(text).substr(x + 1), h))
    throw InputError("--size: '" + text + "' is not WIDTHxHEIGHT, e.g. 1280x720");
  return {w, h};
}

void validate(const RenderOptions& o) {
  const std::string size = std::to_string(o.width) + "x" + std::to_string(o.height);
  if (o.width < kMinSide || o.height < kMinSide || o.width > kMaxSide || o.height > kMaxSide)
    throw InputError("--size " + size + ": each side must lie in [" + std::to_string(kMinSide) + ", " +
                     std::to_string(kMaxSide) + "] pixels");
  if (o.width % 2 != 0 || o.height % 2 != 0)
    throw InputError("--size " + size + ": width and height must be even (yuv420p video)");
  if (!(o.fps > 0.0) || o.fps > 240.0) throw InputError("--fps: must lie in (0, 240]");
  if (o.samples < 0 || o.samples > 16) throw InputError("samples: must lie in [0, 16]");
  if (o.time_s && !(*o.time_s >= 0.0)) throw InputError("--time: must be >= 0 s");
}

OutputKind output_kind(const fs::path& out) {
  const std::string s = out.string();
  if (!s.empty() && s.back() == '/') return OutputKind::PngFrames;
  if (fs::is_directory(out)) return OutputKind::PngFrames;
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return OutputKind::Png;
  if (ext == ".mp4") return OutputKind::Mp4;
  if (ext == ".gif") return OutputKind::Gif;
  throw InputError("--out " + s + ": expected FILE.png, FILE.mp4, FILE.gif or DIR/ (PNG frames)");
}

struct Renderer::Impl {
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<FontAtlas> font;
  std::unique_ptr<Painter2D> painter;
  std::unique_ptr<RenderTarget> target;
  std::unique_ptr<TopView> top;
  std::unique_ptr<ChaseView> chase;
  Image image;
  std::vector<std::uint8_t> yuv;
};

Renderer::Renderer(std::vector<RunTrack> runs, const RenderOptions& options)
    : runs_(std::move(runs)), options_(options), impl_(std::make_unique<Impl>()) {
  validate(options_);
  if (runs_.empty()) throw InputError("nothing to render: no runs");
  for (const auto& r : runs_) duration_s_ = std::max(duration_s_, r.duration_s());
  impl_->context = create_offscreen_context(options_.backend);
  const GlApi& gl = impl_->context->gl();
  impl_->font = std::make_unique<FontAtlas>(default_font_path(), style::face_sizes(options_.height));
  impl_->painter = std::make_unique<Painter2D>(gl, *impl_->font);
  GLint max_samples = 1;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = options_.samples > 0 ? options_.samples : 1;
  impl_->target = std::make_unique<RenderTarget>(gl, options_.width, options_.height,
                                                 std::clamp(samples, 1, std::max(1, max_samples)));
  if (options_.view == ViewKind::Top)
    impl_->top = std::make_unique<TopView>(runs_, options_.width, options_.height, impl_->target->samples(),
                                           *impl_->painter, *impl_->font, gl);
  else
    impl_->chase =
        std::make_unique<ChaseView>(runs_, options_.width, options_.height, *impl_->painter, *impl_->font, gl);
}

Renderer::~Renderer() = default;

void Renderer::draw(double time_s) {
  impl_->context->make_current();
  impl_->target->bind();
  if (impl_->top)
    impl_->top->draw(time_s, *impl_->target);
  else
    impl_->chase->draw(time_s);
}

const Image& Renderer::frame(double time_s) {
  draw(time_s);
  impl_->target->read(impl_->image);
  return impl_->image;
}

const std::vector<std::uint8_t>& Renderer::frame_yuv420p(double time_s) {
  draw(time_s);
  impl_->target->read_yuv420p(impl_->yuv);
  return impl_->yuv;
}

int Renderer::frame_count() const { return static_cast<int>(frames_for(duration_s_, options_.fps)); }

double frames_for(double duration_s, double fps) {
  // In double: 1e300 s at 30 fps is no int. Refused beyond kMaxFrames.
  const double frames = std::floor(std::max(0.0, duration_s) * fps + 1e-9) + 1.0;
  if (!(frames <= kMaxFrames)) {
    std::ostringstream m;
    m.precision(10);
    m << "--fps " << fps << ": the runs last " << duration_s << " s, which asks for " << frames
      << " frames; the limit is " << kMaxFrames << " frames (lower --fps, or render one PNG)";
    throw InputError(m.str());
  }
  return frames;
}

double Renderer::frame_time(int index) const { return std::min(index / options_.fps, duration_s_); }

const TopLayout* Renderer::top_layout() const { return impl_->top ? &impl_->top->layout() : nullptr; }

std::string Renderer::gl_description() const {
  return std::string(backend_name(options_.backend)) + ": " + impl_->context->renderer_description() + ", " +
         std::to_string(impl_->target->samples()) + "x MSAA";
}

int render_to(const std::vector<RunTrack>& runs, const fs::path& out, const RenderOptions& options,
              const Progress& progress) {
  validate(options);
  const OutputKind kind = output_kind(out);
  if (kind != OutputKind::Png) {  // the frame count, before any context, program or file
    double duration_s = 0.0;
    for (const auto& r : runs) duration_s = std::max(duration_s, r.duration_s());
    (void)frames_for(duration_s, options.fps);
  }
  if (kind == OutputKind::Mp4 || kind == OutputKind::Gif) {
    if (!find_ffmpeg())
      throw RenderError("ffmpeg not found on PATH: install Debian's ffmpeg to write " + out.string() +
                        " (PNG frames need no ffmpeg: --out DIR/)");
  }
  const fs::path parent = kind == OutputKind::PngFrames ? fs::path(out).parent_path().parent_path() : out.parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw InputError("--out " + out.string() + ": directory " + parent.string() + " does not exist");

  RenderOptions chosen = options;
  if (kind == OutputKind::Png && chosen.view == ViewKind::Chase && chosen.samples == 0)
    chosen.samples = kChaseStillSamples;
  Renderer renderer(runs, chosen);
  if (kind == OutputKind::Png) {
    const double t = options.time_s.value_or(renderer.duration_s());
    write_png(renderer.frame(t), out);
    if (progress) progress(1, 1);
    return 1;
  }
  const int total = renderer.frame_count();
  if (kind == OutputKind::PngFrames) {
    fs::create_directories(out);
    for (int k = 0; k < total; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", k);
      write_png(renderer.frame(renderer.frame_time(k)), out / name);
      if (progress) progress(k + 1, total);
    }
    return total;
  }
  VideoWriter video(out, kind == OutputKind::Mp4 ? VideoFormat::Mp4 : VideoFormat::Gif, options.width,
                    options.height, options.fps);
  for (int k = 0; k < total; ++k) {
    if (kind == OutputKind::Mp4)
      video.write(renderer.frame_yuv420p(renderer.frame_time(k)));
    else
      video.write(renderer.frame(renderer.frame_time(k)).rgb);
    if (progress) progress(k + 1, total);
  }
  video.finish();
  return total;
}

CompareFigures write_compare_figures(const fs::path& compare_dir, const std::optional<fs::path>& video,
                                     const RenderOptions& options, const Progress& progress) {
  const std::vector<RunTrack> runs = load_runs(compare_dir);
  CompareFigures result;
  RenderOptions figure = options;
  figure.view = ViewKind::Top;
  result.figure = compare_dir / "compare.png";
  render_to(runs, result.figure, figure);
  if (video) {
    render_to(runs, *video, options, progress);
    result.video = video;
  }
  return result;
}

}  // namespace trike::render
