# Every third-party dependency, found once (see docs/architecture.md and the dependency notes).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)

# OMPL: its CMake variables name Boost .so files apt does not install; link libompl.so only.
find_package(ompl QUIET)
find_package(Boost 1.74 REQUIRED)
if(ompl_FOUND)
  list(GET OMPL_LIBRARIES 0 _placecover_ompl_so)
  add_library(placecover_ompl_iface INTERFACE)
  add_library(ompl::ompl ALIAS placecover_ompl_iface)
  target_link_libraries(placecover_ompl_iface INTERFACE ${_placecover_ompl_so} Eigen3::Eigen
                                                        Boost::headers)
  target_include_directories(placecover_ompl_iface SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
endif()

if(PLACECOVER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(orocos_kdl QUIET)
endif()
if(PLACECOVER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Reachability map slices as PNG pictures (libpng's simplified write API).
find_package(PNG 1.6 REQUIRED)
