// libFuzzer harness: the solution / summary JSON reader behind `placecover report`
// (io::loadReportData on a file holding the input, then io::renderReportHtml of its data).
//
// The working folder is the source folder, so a solution's recorded scenario.file
// (scenarios/small_humanoid/scenario.yaml) and robot files resolve as they did for the plan. When
// PLACECOVER_FUZZ_REPORT_RUN names a solution.json (scripts/fuzz.sh sets it), it is copied to
// run_000/solution.json beside the input, the run an evaluation summary.json refers to.
// Expected: a report data document or a placecover::Error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "fuzz_support.hpp"
#include "placecover/io/report.hpp"

namespace {

constexpr const char* kHarness = "fuzz_report";
std::filesystem::path g_input;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize(/*enter_source_dir=*/true);
  const auto& dir = placecover::fuzz::scratchDir();
  g_input = dir / "solution.json";
  if (const char* run = std::getenv("PLACECOVER_FUZZ_REPORT_RUN"); run != nullptr && *run != '\0') {
    std::ifstream in(run, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::create_directories(dir / "run_000");
    placecover::fuzz::writeFile(dir / "run_000" / "solution.json", text);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = placecover::fuzz::bytesOf(data, size);
  placecover::fuzz::writeFile(g_input, text);
  return placecover::fuzz::runOne(kHarness, [&] {
    placecover::io::ReportOptions options;
    options.warn = [](const std::string&) {};
    const nlohmann::json report = placecover::io::loadReportData(g_input, options);
    (void)placecover::io::renderReportHtml(report, "");
  });
}
