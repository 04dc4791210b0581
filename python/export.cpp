// pc.export: `placecover export` from Python (docs/export.md, docs/python.md).
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/io/trajectory_export.hpp"

namespace placecover::python {

namespace {
using namespace pybind11::literals;

std::optional<std::string> exportTrajectories(const py::object& solution, const std::string& format,
                                              double dt,
                                              const std::optional<std::filesystem::path>& out,
                                              const std::optional<std::string>& encoding) {
  io::ExportFormat f = io::ExportFormat::kCsv;
  try {
    f = io::exportFormat(format, encoding.value_or(""), out.value_or(""));
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("export: ") + e.what());
  }
  if (out) checkReplaceable(*out);
  io::StoredSolution stored;
  std::string source;
  if (py::hasattr(solution, "to_json")) {  // a pc.Solution
    source = "solution";
    const std::string text = solution.attr("to_json")().cast<std::string>();
    stored = io::storedSolutionOf(nlohmann::json::parse(text), source);
  } else {
    const auto path = solution.cast<std::filesystem::path>();
    source = path.string();
    stored = io::readStoredSolution(path);
  }
  std::vector<pipeline::SampledTrajectory> sampled;
  std::vector<pipeline::SampledLeg> legs;
  try {
    py::gil_scoped_release release;
    sampled = pipeline::sampleStoredTrajectories(stored.partials, dt);
    legs = pipeline::sampleStoredLegs(stored.legs, dt);  // legs without a path are left out
  } catch (const InvalidArgument& e) {
    throw ParseError(source, e.what());
  }
  std::string text = io::formatMission(stored, sampled, legs, f);
  if (!out) return text;
  writeFileAtomic(*out, text);
  return std::nullopt;
}
}  // namespace

void bindExport(py::module_& m) {
  m.def("export", &exportTrajectories, "solution"_a, py::kw_only(), "format"_a = "joint_trajectory",
        "dt"_a = 0.01, "out"_a = py::none(), "encoding"_a = py::none(),
        "The timed trajectories of a solution (a solution.json path or a pc.Solution) as "
        "`placecover export` writes them (docs/export.md): format joint_trajectory (YAML or JSON "
        "documents mirroring trajectory_msgs/JointTrajectory, with the base pose) or csv, sampled "
        "every dt s plus the exact end. Returns the text, or writes it atomically to out and "
        "returns None. ValueError naming the file and key on bad input.");
}

}  // namespace placecover::python
