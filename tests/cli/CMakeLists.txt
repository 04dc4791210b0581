# The command-line contract (exit codes, one-line errors, atomic outputs), run on the binary.
add_test(NAME cli.contract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
                                   $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
# Interruption (SIGINT/SIGTERM keep the work done), safe writes, safe folder names, messages.
add_test(NAME cli.signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals_test.sh
                                  $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
# The input-limits policy (docs/limits.md): bad input of every kind exits 2 in bounded time.
add_test(NAME cli.limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits_test.sh
                                 $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
# `placecover export`: the JointTrajectory export of every bundled scenario (small copies) passes a
# re-implementation of joint_trajectory_controller's acceptance rules (base legs included); CSV;
# bad input; and the independent check of every mission leg (leg_check).
add_test(NAME cli.export COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_test.sh
                                 $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR}
                                 $<TARGET_FILE:leg_check>)
set_tests_properties(cli.export PROPERTIES SKIP_RETURN_CODE 77)
# robots/tiago + scenarios/tiago_hood load, `robot check` is clean and a small copy plans in both
# modes (skipped without the TIAGo model in ../shared/models or PLACECOVER_MODELS_DIR).
add_test(NAME cli.tiago_hood COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiago_hood_test.sh
                                     $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.tiago_hood PROPERTIES SKIP_RETURN_CODE 77)
# The independent check of the mission legs that export_test.sh runs on every small plan.
add_executable(leg_check leg_check.cpp)
target_link_libraries(leg_check PRIVATE placecover::io_plan placecover_warnings)
# Issue 23's independent check of the exported trajectories (1 ms samples, own differences, state
# validator) on small copies of the bundled scenarios in both modes (bench/planner/trajectory_check).
if(PLACECOVER_BUILD_BENCH)
  add_test(NAME cli.trajectory_check
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_check_test.sh
                   $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:trajectory_check>)
endif()
