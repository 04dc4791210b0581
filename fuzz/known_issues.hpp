#pragma once
/// @file
/// Inputs of findings that are reported but not fixed yet (fuzz/README.md, docs/benchmarks.md
/// "Fuzzing"). With PLACECOVER_FUZZ_SKIP_KNOWN=1 (scripts/fuzz.sh sets it while fuzzing, not for
/// fuzz/regressions/) a harness skips such inputs, so that one open defect does not stop the search
/// for others. Each check mirrors one reproducer in fuzz/regressions/; delete it with the fix.

#include <string_view>

namespace placecover::fuzz {

/// True when PLACECOVER_FUZZ_SKIP_KNOWN is set (to anything but "" or "0").
bool skipKnown();

/// yaml-cpp 0.7 YAML::LoadAll never returns (one null document per loop, unbounded memory) on a
/// stray ',' after a document, e.g. "{a: 1}," (jbeder/yaml-cpp#1040, fixed upstream by #1319);
/// io::YamlNode::loadText calls LoadAll. Regression: fuzz/regressions/scenario/.
bool yamlLoadAllLoops(std::string_view text);

/// A URDF whose joints form a cycle (a link that is its own ancestor, e.g. parent = child): the
/// default-tool search in robot::parseUrdf walks getParent() forever. Regression:
/// fuzz/regressions/urdf/, fuzz/regressions/robot/.
bool urdfHasJointCycle(std::string_view xml);

/// assimp 5.2 (Debian) on a Collada primitive (<triangles>, <polylist>, ...) without an <input>
/// or without <p>: ai_assert abort, or gigabytes of allocation. Regression: fuzz/regressions/mesh/.
bool colladaPrimitiveWithoutInputs(std::string_view xml);

/// A JSON number nlohmann::json cannot hold (e.g. 1e4000) throws json::out_of_range, which the
/// report reader's readJsonFile does not catch (it catches json::parse_error only): exit 3.
/// Regression: fuzz/regressions/report/.
bool jsonNumberOverflows(std::string_view text);

/// jsonNumberOverflows, or a solution whose recorded scenario text (inputs.scenario.text, which the
/// report loads with loadScenarioText) makes yamlLoadAllLoops.
bool reportHitsKnownIssue(std::string_view text);

}  // namespace placecover::fuzz
