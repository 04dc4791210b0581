file(GLOB PLACECOVER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(placecover ${PLACECOVER_APP_SOURCES})
target_link_libraries(placecover PRIVATE placecover::placecover CLI11::CLI11 placecover_warnings)
set_target_properties(placecover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The report command inlines the viewer bundle built by scripts/setup.sh (read at run time).
target_compile_definitions(placecover PRIVATE
                           PLACECOVER_VIEWER_BUNDLE="${PROJECT_SOURCE_DIR}/viewer/dist/bundle.js")
# Installed as bin/placecover, the bundle as share/placecover/viewer/bundle.js: `report` uses the
# compiled-in path when it exists, else the installed one beside the binary
# (PLACECOVER_VIEWER_BUNDLE overrides both).
install(TARGETS placecover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/viewer/dist/bundle.js
        DESTINATION ${CMAKE_INSTALL_DATADIR}/placecover/viewer OPTIONAL)
