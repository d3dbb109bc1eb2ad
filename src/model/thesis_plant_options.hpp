#pragma once
// Options of the thesis loop plant (src/model/thesis_plant.hpp): the scene's
// [thesis] table.

namespace trike {

enum class ThesisPositionIntegration {
  World,        // integrate the world-frame velocity (consistent with the text; default)
  LiteralBody,  // TRAJ.C as printed: accumulate body-frame x, y, rotate by the current heading
};

struct ThesisLoopOptions {
  ThesisPositionIntegration position = ThesisPositionIntegration::World;
};

}  // namespace trike
