# The command-line contract (exit codes, one-line errors, atomic outputs), run on the binary.
add_test(NAME cli.contract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
                                   $<TARGET_FILE:placecover> ${PROJECT_SOURCE_DIR})
