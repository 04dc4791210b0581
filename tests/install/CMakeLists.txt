# Installs this build into a scratch prefix, then configures, builds and runs the stand-alone
# consumer in consumer/ against it (find_package(placecover CONFIG REQUIRED)).
get_property(_placecover_layers GLOBAL PROPERTY PLACECOVER_LAYERS)
string(REPLACE ";" "," _placecover_layers "${_placecover_layers}")
# Instrumented libraries (cmake/PlacecoverSanitize.cmake) need the sanitizer runtime at link time.
set(_placecover_consumer_ldflags "")
if(NOT "${PLACECOVER_SANITIZE}" STREQUAL "")
  string(REPLACE ";" "," _placecover_consumer_ldflags "-fsanitize=${PLACECOVER_SANITIZE}")
endif()
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DBUILD_TYPE=$<CONFIG>
                 -DLAYERS=${_placecover_layers}
                 "-DEXE_LINKER_FLAGS=${_placecover_consumer_ldflags}"
                 -DROBOT_YAML=${PROJECT_SOURCE_DIR}/robots/manlift/robot.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
