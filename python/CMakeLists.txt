# The Python module `placecover` (pybind11 from Debian's pybind11-dev; numpy arrays in and out).
# Built into ${CMAKE_CURRENT_BINARY_DIR}, so `PYTHONPATH=<build>/python python3 -c "import
# placecover"` works; installed into ${PLACECOVER_INSTALL_PYTHONDIR}. docs/python.md.
option(PLACECOVER_BUILD_PYTHON "Build the Python module placecover (pybind11)" ON)
if(NOT PLACECOVER_BUILD_PYTHON)
  return()
endif()

# The `python3` on PATH may be another interpreter (a pyenv shim without numpy): pin Debian's,
# which has python3-numpy, python3-pytest and python3-matplotlib (dependency notes, gotcha 7).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

if(NOT DEFINED PLACECOVER_INSTALL_PYTHONDIR)
  set(PLACECOVER_INSTALL_PYTHONDIR "lib/python3/dist-packages"
      CACHE STRING "Python module install directory (relative to CMAKE_INSTALL_PREFIX)")
endif()

# Target placecover_python (the CLI is target `placecover`), file placecover.<soabi>.so.
# NO_EXTRAS: no LTO (slow with one core) and no strip.
pybind11_add_module(placecover_python MODULE NO_EXTRAS module.cpp plan.cpp solution.cpp config.cpp export.cpp)
set_target_properties(placecover_python PROPERTIES OUTPUT_NAME placecover
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# thread_limit.hpp: the CLI's --threads (tbb::global_control), shared with the module.
target_include_directories(placecover_python PRIVATE ${PROJECT_SOURCE_DIR}/apps/placecover)
target_link_libraries(placecover_python PRIVATE placecover::placecover TBB::tbb
                                                nlohmann_json::nlohmann_json placecover_warnings)
install(TARGETS placecover_python LIBRARY DESTINATION ${PLACECOVER_INSTALL_PYTHONDIR})

if(PLACECOVER_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
