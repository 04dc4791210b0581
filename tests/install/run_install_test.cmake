# cmake -P script of the install.consumer test (tests/install/CMakeLists.txt passes the -D values):
# cmake --install BUILD_DIR into WORK_DIR/prefix, configure + build CONSUMER_DIR against it with
# CMAKE_PREFIX_PATH=WORK_DIR/prefix only, check it does not see the source or build tree, run it.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR CONSUMER_DIR GENERATOR CXX_COMPILER ROBOT_YAML)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_install_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if("${BUILD_TYPE}" STREQUAL "")
  set(BUILD_TYPE Release)
endif()
set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${prefix} ${consumer_build})

function(run step)
  message(STATUS "install test: ${step}: ${ARGN}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${step} failed (${rc})")
  endif()
endfunction()

run(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE})

set(configure_args -S ${CONSUMER_DIR} -B ${consumer_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
if(NOT "${CXX_LAUNCHER}" STREQUAL "")
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
if(NOT "${EXE_LINKER_FLAGS}" STREQUAL "")
  list(APPEND configure_args "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")
endif()
if(NOT "${LAYERS}" STREQUAL "")
  list(APPEND configure_args -DPLACECOVER_EXPECTED_LAYERS=${LAYERS})
endif()

# The consumer must use the installed package only: the installed CMake files name no path of
# the source or build tree, and the consumer compiles with neither tree's include folder.
file(GLOB package_files ${prefix}/*/cmake/placecover/*.cmake ${prefix}/*/*/cmake/placecover/*.cmake)
if(package_files STREQUAL "")
  message(FATAL_ERROR "install test: no placecover CMake package under ${prefix}")
endif()
foreach(file ${package_files})
  file(READ ${file} text)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${tree}" pos)
    if(NOT pos EQUAL -1)
      message(FATAL_ERROR "install test: ${file} names ${tree}")
    endif()
  endforeach()
endforeach()

run(configure ${CMAKE_COMMAND} ${configure_args})

file(READ ${consumer_build}/compile_commands.json commands)
foreach(tree ${SOURCE_DIR}/include ${BUILD_DIR}/include)
  string(FIND "${commands}" "${tree}" pos)
  if(NOT pos EQUAL -1)
    message(FATAL_ERROR "install test: the consumer compiles with ${tree}")
  endif()
endforeach()
file(STRINGS ${consumer_build}/CMakeCache.txt found_dir REGEX "^placecover_DIR:")
string(FIND "${found_dir}" "=${prefix}/" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "install test: found placecover outside the prefix (${found_dir})")
endif()

run(build ${CMAKE_COMMAND} --build ${consumer_build} --config ${BUILD_TYPE})
run(run ${consumer_build}/placecover_consumer ${ROBOT_YAML})
