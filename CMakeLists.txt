cmake_minimum_required(VERSION 3.25)
project(placecover VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PLACECOVER_WERROR "Treat warnings as errors" ON)
option(PLACECOVER_BUILD_TESTS "Build tests" ON)
option(PLACECOVER_BUILD_BENCH "Build benchmarks" ON)
# Where python/ installs the placecover module, relative to CMAKE_INSTALL_PREFIX.
set(PLACECOVER_INSTALL_PYTHONDIR "lib/python3/dist-packages"
    CACHE STRING "Python module install directory (relative to CMAKE_INSTALL_PREFIX)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PlacecoverDependencies)
include(PlacecoverTargets)
include(PlacecoverSanitize)  # PLACECOVER_SANITIZE, PLACECOVER_FUZZ

add_subdirectory(src)
add_subdirectory(apps/placecover)
if(PLACECOVER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(python)  # option PLACECOVER_BUILD_PYTHON (python/CMakeLists.txt)
if(PLACECOVER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PLACECOVER_FUZZ)  # libFuzzer harnesses (option in cmake/PlacecoverSanitize.cmake)
  add_subdirectory(fuzz)
endif()

# Install: headers, the static libraries and the CLI, plus a CMake package so that consumers can
# find_package(placecover CONFIG REQUIRED) and link placecover::placecover (every layer) or one
# layer, e.g. placecover::robot (tests/install builds such a consumer against the install tree).
include(CMakePackageConfigHelpers)
set(PLACECOVER_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/placecover"
    CACHE STRING "CMake package install directory (relative to CMAKE_INSTALL_PREFIX)")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
# Generated headers (e.g. placecover/core/version.hpp), if any were configured.
install(DIRECTORY ${PROJECT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} OPTIONAL
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(EXPORT placecoverTargets NAMESPACE placecover:: DESTINATION ${PLACECOVER_INSTALL_CMAKEDIR}
        FILE placecoverTargets.cmake)
configure_package_config_file(cmake/placecoverConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/placecoverConfig.cmake
                              INSTALL_DESTINATION ${PLACECOVER_INSTALL_CMAKEDIR}
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/placecoverConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/placecoverConfig.cmake
              ${PROJECT_BINARY_DIR}/placecoverConfigVersion.cmake
              cmake/PlacecoverDependencies.cmake
        DESTINATION ${PLACECOVER_INSTALL_CMAKEDIR})
