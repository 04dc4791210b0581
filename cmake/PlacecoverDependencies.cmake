# Every third-party dependency, found once (see docs/architecture.md and the dependency notes).
#
# This file is also installed beside placecoverConfig.cmake, which includes it to recreate every
# imported target the exported libraries name: static libraries export their PRIVATE link
# dependencies too, as $<LINK_ONLY:...>. So: a dependency any placecover library links goes into
# the first part (placecover_find_package / placecover_pkg_check_module); build-only tools
# (CLI11, GTest, KDL, benchmark) go into the part after `if(_placecover_in_config) return()`.
#
# In the build, a missing package is a fatal error. Inside find_package(placecover), it makes
# find_dependency set placecover_FOUND to FALSE with a message naming the missing package.
include(CMakeFindDependencyMacro)
if(CMAKE_FIND_PACKAGE_NAME STREQUAL "placecover")
  set(_placecover_in_config TRUE)
else()
  set(_placecover_in_config FALSE)
endif()

# placecover_find_package(<find_package arguments>): REQUIRED in the build, find_dependency in
# the installed config. A macro, so the return() of find_dependency leaves this file.
macro(placecover_find_package)
  if(_placecover_in_config)
    find_dependency(${ARGV})
  else()
    find_package(${ARGV} REQUIRED)
  endif()
endmacro()

# placecover_pkg_check_module(PREFIX module): the pkg-config module as PkgConfig::PREFIX.
macro(placecover_pkg_check_module prefix module)
  if(NOT TARGET PkgConfig::${prefix})
    if(_placecover_in_config)
      pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
      if(NOT ${prefix}_FOUND)
        set(placecover_NOT_FOUND_MESSAGE
            "placecover could not be found because pkg-config module ${module} was not found.")
        set(placecover_FOUND FALSE)
        return()
      endif()
    else()
      pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
    endif()
  endif()
endmacro()

# --- Dependencies of the libraries (also re-found by find_package(placecover)). ---
placecover_find_package(Eigen3 3.3 NO_MODULE)
placecover_find_package(urdfdom)
placecover_find_package(fcl 0.7)
placecover_find_package(assimp)
placecover_find_package(TBB)
placecover_find_package(nlohmann_json 3)
placecover_find_package(yaml-cpp)
placecover_find_package(spdlog)
placecover_find_package(nanoflann)
placecover_find_package(PkgConfig)
placecover_pkg_check_module(ZSTD libzstd)
placecover_pkg_check_module(TINYXML2 tinyxml2)
# TinyXML 1: the XML parser urdfdom 3.0 reads a URDF with (the URDF checks read the same tree).
placecover_pkg_check_module(TINYXML tinyxml)
# pugixml: the XML parser assimp 5.2 reads Collada with (the Collada check reads the same tree).
placecover_pkg_check_module(PUGIXML pugixml)
placecover_pkg_check_module(QHULL qhull_r)
placecover_pkg_check_module(CBC cbc)
# Reachability map slices as PNG pictures (libpng's simplified write API).
placecover_find_package(PNG 1.6)
placecover_find_package(Boost 1.74)

# OMPL: its CMake variables name Boost .so files apt does not install; link libompl.so only.
# An IMPORTED target (not a project target), so the export names it as ompl::ompl and this
# block recreates it for consumers.
if(NOT TARGET ompl::ompl)
  if(_placecover_in_config)
    find_dependency(ompl)
  else()
    find_package(ompl QUIET)
  endif()
  if(ompl_FOUND)
    list(GET OMPL_LIBRARIES 0 _placecover_ompl_so)
    add_library(ompl::ompl INTERFACE IMPORTED)
    set_target_properties(
      ompl::ompl PROPERTIES INTERFACE_LINK_LIBRARIES
                            "${_placecover_ompl_so};Eigen3::Eigen;Boost::headers"
                            INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
    unset(_placecover_ompl_so)
  endif()
endif()

if(_placecover_in_config)
  return()
endif()

# --- Build-only dependencies (apps, tests, benchmarks). ---
find_package(CLI11 REQUIRED)
if(PLACECOVER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(orocos_kdl QUIET)
endif()
if(PLACECOVER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
