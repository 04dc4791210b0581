// The setting rows of the placement choices relation "verified" and selector / improve "ilp"
// (their code is placement::VerifiedPlanner, configured by pipeline::verifiedSettings).
#include "placecover/core/limits.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::pipeline {

namespace {
constexpr SettingRow kVerifiedRows[] = {
    number("algorithm.reach_dilation", "", PLACECOVER_FIELD(algorithm.reach_dilation), 1,
           closed(0, 8), "voxels added to the map's reach bound")
        .verifies(),
    number("algorithm.verify_ik_attempts", "", PLACECOVER_FIELD(algorithm.verify_ik_attempts), 4,
           closed(1, 1000), "IK attempts per verified pose x point pair")
        .verifies(),
    number("algorithm.verify_slack", "", PLACECOVER_FIELD(algorithm.verify_slack), 0.6,
           closed(0, 1),
           "fraction of coverage_radius from the point, towards the base, where the last IK "
           "attempt of a verified pair aims (0: at the point)")
        .verifies(),
    flag("algorithm.verify_slack_disc", PLACECOVER_FIELD(algorithm.verify_slack_disc), true,
         "an uncovered point's witness-seed and slack attempts aim at the whole disc of "
         "coverage_radius around it in its normal's plane, not at the point and the one slack "
         "point towards the base")
        .verifies(),
    flag("algorithm.verify_quick_reject", PLACECOVER_FIELD(algorithm.verify_quick_reject), true,
         "fewer IK attempts for verified pairs the first attempts show infeasible: one witness "
         "seed for an uncovered point, no slack attempt from the transport configuration after "
         "a miss by more than coverage_radius")
        .verifies(),
};
constexpr SettingRow kSetCoverRows[] = {
    number("algorithm.ilp_time_limit", "s", PLACECOVER_FIELD(algorithm.ilp_time_limit), 10.0,
           aboveUpTo(0, limits::kMaxIlpTimeLimit, true), "CBC time limit of the set-cover step"),
};
}  // namespace

SettingRows verifiedRelationSettings() { return rowsOf(kVerifiedRows); }
SettingRows setCoverSettings() { return rowsOf(kSetCoverRows); }

}  // namespace placecover::pipeline
