# The HTML report: schema of the embedded data (C++), the viewer's parsing (node --test), the
# CLI's bad-input contract, and a browser test of real reports in Debian's headless chromium.
file(GLOB PLACECOVER_REPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
placecover_add_test(test_report SOURCES ${PLACECOVER_REPORT_TESTS} DEPS placecover::io_plan)

set(_viewer ${PROJECT_SOURCE_DIR}/viewer)
set(_e2e ${PROJECT_BINARY_DIR}/report-e2e)
find_program(PLACECOVER_NODE node)
add_test(NAME report.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_cli_test.sh
                                 $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
if(NOT PLACECOVER_NODE)
  message(WARNING "node not found: the viewer and browser tests are not registered "
                  "(run scripts/setup.sh)")
  return()
endif()
add_test(NAME report.viewer_unit COMMAND ${PLACECOVER_NODE} --test ${_viewer}/test/unit/)

# Plan the two paper scenarios, write their reports (and one of an evaluation), open them all.
set(_reports "")
foreach(scenario manlift_facade humanoid_conveyor)
  add_test(NAME report.plan.${scenario}
           COMMAND placecover plan ${PROJECT_SOURCE_DIR}/scenarios/${scenario}/scenario.yaml
                   --out ${_e2e}/${scenario})
  set_tests_properties(report.plan.${scenario} PROPERTIES FIXTURES_SETUP report_solutions
                                                          TIMEOUT 600)
  add_test(NAME report.html.${scenario}
           COMMAND placecover report ${_e2e}/${scenario}/solution.json)
  set_tests_properties(report.html.${scenario} PROPERTIES FIXTURES_REQUIRED report_solutions
                                                          FIXTURES_SETUP report_pages)
  list(APPEND _reports ${_e2e}/${scenario}/report.html)
endforeach()
add_test(NAME report.evaluate.small_humanoid
         COMMAND placecover evaluate ${PROJECT_SOURCE_DIR}/scenarios/small_humanoid/scenario.yaml
                 --runs 3 --out ${_e2e}/evaluation_small_humanoid)
set_tests_properties(report.evaluate.small_humanoid PROPERTIES FIXTURES_SETUP report_solutions)
add_test(NAME report.html.evaluation
         COMMAND placecover report ${_e2e}/evaluation_small_humanoid/summary.json)
set_tests_properties(report.html.evaluation PROPERTIES FIXTURES_REQUIRED report_solutions
                                                       FIXTURES_SETUP report_pages)
list(APPEND _reports ${_e2e}/evaluation_small_humanoid/report.html)
# A hand-written solution of a one-joint arm made of STL meshes (embedded mesh loading).
add_test(NAME report.html.mesh_arm
         COMMAND placecover report ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/mesh_arm/solution.json
                 --out ${_e2e}/mesh_arm/report.html)
set_tests_properties(report.html.mesh_arm PROPERTIES FIXTURES_SETUP report_pages)
list(APPEND _reports ${_e2e}/mesh_arm/report.html)
list(JOIN _reports "," _report_list)
add_test(NAME report.browser COMMAND ${PLACECOVER_NODE} --test ${_viewer}/test/browser.test.mjs)
set_tests_properties(report.browser PROPERTIES FIXTURES_REQUIRED report_pages TIMEOUT 600
                     ENVIRONMENT "PLACECOVER_REPORTS=${_report_list}"
                     RUN_SERIAL TRUE)
