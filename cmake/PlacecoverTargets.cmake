# Helpers that give every placecover target the same flags.
add_library(placecover_warnings INTERFACE)
target_compile_options(placecover_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor -Wold-style-cast
                                                     -Wno-restrict -Wno-stringop-overflow)
if(PLACECOVER_WERROR)
  target_compile_options(placecover_warnings INTERFACE -Werror)
endif()

# placecover_add_layer(NAME SOURCES ... DEPS ...): static library placecover::NAME.
function(placecover_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(placecover_${name} STATIC ${ARG_SOURCES})
  add_library(placecover::${name} ALIAS placecover_${name})
  target_include_directories(placecover_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(placecover_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
                                                                    placecover_warnings)
endfunction()

# placecover_add_test(NAME SOURCES ... DEPS ...): a GoogleTest binary registered with ctest.
function(placecover_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main
                                        placecover_warnings)
  target_compile_definitions(${name} PRIVATE PLACECOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
                       "PLACECOVER_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
