#pragma once
// The scene's limits (scenes/README.md, "Limits"), in a header of their own
// so that readers of recorded runs (trike render) apply the same ones
// without the scene loader.

#include <cstddef>
#include <cstdint>

namespace trike {

// Resource limits (scenes/README.md, "Limits"), checked before anything is
// allocated for a run, so a mistyped exponent is bad input, not an
// out-of-memory crash or a run that never ends.
inline constexpr long long kMaxControlPeriods = 1'000'000;   // duration_s / control_period_s
inline constexpr std::size_t kMaxObstacles = 10'000;          // [[obstacles]] and [[walls]] entries
inline constexpr std::size_t kMaxPolygonVertices = 1'000;     // an obstacle's vertices_m (checked pairwise for crossings)
inline constexpr long long kMaxSubstepsPerPeriod = 10'000;    // control_period_s / exact.substep_s (bullet.physics_step_s)
inline constexpr long long kMaxSubsteps = 100'000'000;        // duration_s / exact.substep_s (bullet.physics_step_s)
inline constexpr int kMaxRays = 3600;                         // sensor.rays
inline constexpr int kMaxBeamRays = 101;                      // sensor.beam_rays, per ring direction
inline constexpr int kMaxSolverIterations = 10'000;           // bullet.solver_iterations
inline constexpr std::uintmax_t kMaxInputFileBytes = 16u << 20;  // a scene or sweep file, 16 MiB
// Physical range of the scene's geometry: every coordinate (start, goal,
// obstacle centres) lies in [-kMaxCoordinate_m, kMaxCoordinate_m] and every
// length (radii, heights, tolerances, influence radius, sensor range) in
// (0, kMaxCoordinate_m]. 1000 km is far beyond any tricycle scene, and it keeps
// every difference, norm and square of the geometry (about 1e13 m^2 at most)
// finite and exact enough, so that clearance and containment never overflow.
inline constexpr double kMaxCoordinate_m = 1e6;

}  // namespace trike
