# pytest suites of the Python module (python/), one ctest test per file, run with the module's
# interpreter (Debian's /usr/bin/python3: numpy, pytest, matplotlib), plus the example script.
# Added by python/CMakeLists.txt (ctest -R python runs them all).
set(_placecover_py_env
    "PYTHONPATH=$<TARGET_FILE_DIR:placecover_python>"
    "PYTHONDONTWRITEBYTECODE=1"
    "MPLBACKEND=Agg"
    "PLACECOVER_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "PLACECOVER_CLI=$<TARGET_FILE:placecover>"
    "PLACECOVER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache")
file(GLOB _placecover_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS _placecover_py_tests)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${_placecover_py_env}"
                                                 LABELS python TIMEOUT 300)
endforeach()

add_test(NAME python.example_plot_coverage
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/plot_coverage.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/coverage.png --threads 2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.example_plot_coverage
                     PROPERTIES ENVIRONMENT "${_placecover_py_env}" LABELS python TIMEOUT 300
                                PASS_REGULAR_EXPRESSION "wrote .*coverage\\.png")

# The module after `cmake --install` into a scratch prefix, imported from there (docs/python.md).
add_test(NAME python.install_import
         COMMAND sh -c [=["$1" --install "$2" --prefix "$3" >/dev/null && PYTHONPATH="$3/$4" "$5" -c 'import sys, placecover; assert placecover.__file__.startswith(sys.argv[1]), placecover.__file__; print(placecover.__version__)' "$3"]=]
                 sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/prefix
                 ${PLACECOVER_INSTALL_PYTHONDIR} ${Python_EXECUTABLE})
set_tests_properties(python.install_import PROPERTIES LABELS python TIMEOUT 300)
