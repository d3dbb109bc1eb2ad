// libFuzzer harness: the sweep-file reader and run planner on arbitrary
// bytes. The input is written as sweep.toml into a scratch directory that
// also holds base.toml (a copy of scenes/fig5_4a.toml), so that a sweep
// naming base = "base.toml" reaches the axes, the random obstacle fields and
// the resolution of each run. Any input must plan or raise InputError.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "batch/batch_plan.hpp"

namespace {

namespace fs = std::filesystem;

// Resolving a run loads a scene; inputs whose axes multiply to more runs than
// this are only read and checked (sweep_axes), to keep an execution short.
constexpr std::size_t kMaxPlannedRuns = 64;

const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("trike_sweep_fuzzer_" + std::to_string(::getpid()));
    fs::create_directories(d);
    fs::copy_file(fs::path(TRIKE_SOURCE_DIR) / "scenes" / "fig5_4a.toml", d / "base.toml",
                  fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path sweep = scratch_dir() / "sweep.toml";
  {
    std::ofstream out(sweep, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    std::size_t runs = 1;
    for (const auto& axis : trike::batch::sweep_axes(sweep.string())) {
      if (axis.values.empty()) std::abort();  // the reader refuses empty axes
      runs *= axis.values.size();
      if (runs > kMaxPlannedRuns) break;
    }
    if (runs <= kMaxPlannedRuns) {
      const trike::batch::BatchPlan plan = trike::batch::plan_batch({}, {sweep.string()});
      for (const auto& run : plan.runs)
        if (run.resolves == !run.error.empty()) std::abort();  // a run resolves or says why not
      // Resolved again when it runs, a run gives what planning saw.
      for (const auto& run : plan.runs)
        if (plan.resolve(run.index).scene.has_value() != run.resolves) std::abort();
    }
  } catch (const trike::InputError&) {
  }
  return 0;
}
