// Every thesis figure's scene runs on the thesis loop plant and its
// [expect] block holds (outcome, reach-time window, clearance); the windows
// and how they were set are in each scene file.

#include <gtest/gtest.h>

#include <string>

#include "runner/runner.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

class ThesisScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ThesisScene, RunsOnTheThesisPlantAndItsExpectationsHold) {
  const Scene scene = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/" + GetParam() + ".toml");
  ASSERT_TRUE(scene.expect.outcome.has_value()) << "every thesis scene states its expected outcome";
  ASSERT_EQ(scene.expect.plant.value_or(""), "thesis");
  auto plant = make_plant("thesis", scene);
  auto sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);
  const RunResult result = run_closed_loop(scene, *plant, *sensor, controller);
  const auto check = check_expectations(scene.expect, result.summary);
  ASSERT_TRUE(check.has_value());
  std::string failures;
  for (const auto& f : check->failures) failures += f + "; ";
  EXPECT_TRUE(check->held) << failures;
  EXPECT_GT(result.summary.path_length_m, 5.0);  // the robot really drove
}

INSTANTIATE_TEST_SUITE_P(Chapter5, ThesisScene,
                         ::testing::Values("fig5_1a", "fig5_1b", "fig5_4a", "fig5_4b", "fig5_7a", "fig5_7b", "fig5_10a",
                                           "fig5_10b", "fig5_13"));

// The plant field of [expect] keeps a thesis expectation off other plants.
TEST(ThesisScene, ExpectationsForAnotherPlantAreNotChecked) {
  Expectations e;
  e.plant = "thesis";
  e.outcome = "reached";
  RunSummary s;
  s.plant = "bullet";
  s.outcome = Outcome::Trapped;
  EXPECT_FALSE(check_expectations(e, s).has_value());
  s.plant = "thesis";
  ASSERT_TRUE(check_expectations(e, s).has_value());
  EXPECT_FALSE(check_expectations(e, s)->held);
}

}  // namespace
}  // namespace trike
