placecover_add_layer(core
  SOURCES error.cpp rng.cpp log.cpp atomic_file.cpp limits.cpp format.cpp
  PRIVATE_DEPS spdlog::spdlog)
# placecover/core/version.hpp (kVersion) is generated into the build folder.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/placecover/core/version.hpp @ONLY)
target_include_directories(placecover_core
                           PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
