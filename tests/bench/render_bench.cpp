// Offscreen rendering speed on llvmpipe: frames per second of the top view at
// 640x480 and the chase view at 1280x720 (draw + resolve + read back), and
// the wall time to turn a recorded 90 s run into a 30 fps MP4 end to end
// (ffmpeg's libx264 included). llvmpipe uses LP_NUM_THREADS threads
// (default: one per core). Aims: top >= 200 fps, chase >= 30 fps, MP4 < 30 s.

#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>

#include "render/renderer.hpp"
#include "render/video_writer.hpp"
#include "render_fixture.hpp"

namespace {
namespace fs = std::filesystem;
using namespace trike;
using namespace trike::render_fixture;

// CPU seconds used so far by this process (all threads: llvmpipe rasterises
// on its own threads) and by its waited-for children (ffmpeg). On a shared
// machine wall time depends on the load; CPU time per frame does not.
double cpu_seconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    total += u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return total;
}

// A 90 s run at the thesis's 10 ms control period: laps around two obstacles.
const fs::path& recorded_run() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("trike_render_bench_" + std::to_string(::getpid()));
    SyntheticScene scene;
    scene.name = "bench: 90 s";
    scene.obstacles = {{5.0, 5.0, 1.0}, {8.0, 2.0, 0.6}};
    scene.goal_x_m = 9, scene.goal_y_m = 9;
    scene.sensor_range_m = 3.0;
    write_synthetic_run(d / "thesis", scene, "thesis", 90.0, 0.01, circle_lap(5.0, 5.0, 3.0, 45.0));
    write_synthetic_run(d / "exact", scene, "exact", 90.0, 0.01, circle_lap(5.0, 5.0, 3.2, 45.0));
    return d;
  }();
  return dir;
}

void frames(benchmark::State& state, render::ViewKind view, int width, int height) {
  render::RenderOptions options;
  options.view = view;
  options.width = width, options.height = height;
  options.samples = static_cast<int>(state.range(0));
  options.backend = state.range(1) == 0 ? render::GlBackend::OSMesa : render::GlBackend::Egl;
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>(render::load_runs(recorded_run()), options);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.SetLabel(renderer->gl_description());
  renderer->frame(0.0);  // llvmpipe compiles its shader variants on first use
  int k = 0;
  const double cpu0 = cpu_seconds();
  for (auto _ : state) {
    const render::Image& image = renderer->frame(renderer->frame_time(k));
    benchmark::DoNotOptimize(image.rgb.data());
    k = (k + 7) % renderer->frame_count();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = 1e3 * (cpu_seconds() - cpu0) / static_cast<double>(state.iterations());
}

void BM_TopView640x480(benchmark::State& state) { frames(state, render::ViewKind::Top, 640, 480); }
void BM_ChaseView1280x720(benchmark::State& state) { frames(state, render::ViewKind::Chase, 1280, 720); }

// Args: {MSAA samples (1 is the default of videos), backend (0 osmesa, 1 egl)}.
void backends(benchmark::internal::Benchmark* b) {
  for (int samples : {1, 4}) {
    b->Args({samples, 0});
#ifdef TRIKE_HAVE_EGL
    b->Args({samples, 1});
#endif
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(BM_TopView640x480)->Apply(backends);
BENCHMARK(BM_ChaseView1280x720)->Apply(backends);

// 90 s run -> 2701 frames -> MP4, top view at 1280x720 (arg 0) or chase (arg 1).
void BM_Mp4Of90sRun(benchmark::State& state) {
  if (!render::find_ffmpeg()) {
    state.SkipWithError("ffmpeg not on PATH");
    return;
  }
  render::RenderOptions options;
  options.view = state.range(0) == 0 ? render::ViewKind::Top : render::ViewKind::Chase;
  const fs::path out = recorded_run() / "bench.mp4";
  int frames = 0;
  const double cpu0 = cpu_seconds();
  for (auto _ : state) frames = render::render_to(render::load_runs(recorded_run()), out, options);
  state.counters["frames"] = frames;
  state.counters["cpu_s_with_ffmpeg"] = cpu_seconds() - cpu0;
  state.SetLabel(options.view == render::ViewKind::Top ? "top 1280x720" : "chase 1280x720");
  fs::remove(out);
}
BENCHMARK(BM_Mp4Of90sRun)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(recorded_run(), ec);
  return 0;
}
