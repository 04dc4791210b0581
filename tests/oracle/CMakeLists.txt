# orocos-KDL cross-check of robot FK and tool Jacobian (tests/oracle/kdl_oracle_test.cpp).
# A separate binary that never links OMPL: the two clash inside one process (dependency notes,
# gotcha 2). KDL is only a test oracle and appears nowhere else in the project.
if(NOT orocos_kdl_FOUND)
  message(STATUS "placecover: orocos_kdl not found; the KDL oracle test is not built")
  return()
endif()

placecover_add_test(test_oracle_kdl
  SOURCES kdl_oracle_test.cpp
  DEPS placecover::robot placecover::io urdfdom::urdfdom_model yaml-cpp ${orocos_kdl_LIBRARIES})
target_include_directories(test_oracle_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})

# kdl_parser (Debian libkdl-parser-dev) converts urdfdom -> KDL::Tree independently of our loader.
# Its CMake config pulls in ROS ament, so find the pieces directly. Without it the test uses its
# own urdfdom -> KDL conversion (KDL still computes the kinematics).
option(PLACECOVER_ORACLE_KDL_PARSER "Use kdl_parser (when found) to build the oracle's KDL tree" ON)
find_library(PLACECOVER_KDL_PARSER_LIBRARY kdl_parser)
find_path(PLACECOVER_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_path(PLACECOVER_TINYXML_INCLUDE_DIR tinyxml.h)   # kdl_parser.hpp includes it
if(PLACECOVER_ORACLE_KDL_PARSER AND PLACECOVER_KDL_PARSER_LIBRARY
   AND PLACECOVER_KDL_PARSER_INCLUDE_DIR AND PLACECOVER_TINYXML_INCLUDE_DIR)
  target_compile_definitions(test_oracle_kdl PRIVATE PLACECOVER_HAVE_KDL_PARSER=1)
  target_include_directories(test_oracle_kdl SYSTEM PRIVATE ${PLACECOVER_KDL_PARSER_INCLUDE_DIR}
                                                            ${PLACECOVER_TINYXML_INCLUDE_DIR})
  target_link_libraries(test_oracle_kdl PRIVATE ${PLACECOVER_KDL_PARSER_LIBRARY}
                                                PkgConfig::TINYXML2)
else()
  message(STATUS "placecover: test_oracle_kdl converts URDF to KDL itself (no kdl_parser)")
endif()
