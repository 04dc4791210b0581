# Helpers that give every placecover target the same flags.
include(GNUInstallDirs)

# Warning flags: linked PRIVATE and only as $<BUILD_INTERFACE:...> by the layers, so the
# installed export never names it.
add_library(placecover_warnings INTERFACE)
target_compile_options(placecover_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor -Wold-style-cast
                                                     -Wno-restrict -Wno-stringop-overflow)
if(PLACECOVER_WERROR)
  target_compile_options(placecover_warnings INTERFACE -Werror)
endif()

# placecover_add_layer(NAME SOURCES ... DEPS ... PRIVATE_DEPS ...): static library
# placecover::NAME (target placecover_NAME), installed and exported as placecover::NAME in the
# export set placecoverTargets. Public headers: include/placecover/NAME/ (installed by the
# top-level CMakeLists.txt) and generated ones under ${PROJECT_BINARY_DIR}/include.
# Every third-party target in DEPS or PRIVATE_DEPS must be found in PlacecoverDependencies.cmake
# (above its build-only part), or find_package(placecover) cannot recreate it.
function(placecover_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(placecover_${name} STATIC ${ARG_SOURCES})
  add_library(placecover::${name} ALIAS placecover_${name})
  set_target_properties(placecover_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(
    placecover_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                              $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(placecover_${name} PUBLIC ${ARG_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:placecover_warnings>)
  install(TARGETS placecover_${name} EXPORT placecoverTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set_property(GLOBAL APPEND PROPERTY PLACECOVER_LAYERS ${name})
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
