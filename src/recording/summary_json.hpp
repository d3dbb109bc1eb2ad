#pragma once
// DIR/summary.json: what a run was and how it ended (keys listed in
// scenes/README.md, "Outputs").

#include <nlohmann/json.hpp>
#include <optional>

#include "runner/outcome.hpp"
#include "runner/runner.hpp"

namespace trike {

nlohmann::json summary_json(const Scene& scene, const RunSummary& summary, const nlohmann::json& settings,
                            const std::optional<ExpectationCheck>& expectation);

}  // namespace trike
