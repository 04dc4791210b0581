placecover_add_layer(core
  SOURCES error.cpp rng.cpp log.cpp atomic_file.cpp
  PRIVATE_DEPS spdlog::spdlog)
