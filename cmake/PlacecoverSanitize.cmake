# Sanitizer and fuzzing instrumentation of every project target (libraries, CLI, tests, benchmarks,
# fuzz harnesses). Included by the top-level CMakeLists.txt before any target is defined, so the
# directory-wide add_compile_options/add_link_options below reach all of them; third-party
# libraries (Debian packages) stay uninstrumented. The flags are build-only: the installed CMake
# package never names them.
#
#   -DPLACECOVER_SANITIZE=address,undefined   a comma list passed to -fsanitize= (g++ or clang);
#                                             adds -fno-omit-frame-pointer and
#                                             -fno-sanitize-recover=undefined (every UB report is
#                                             fatal). scripts/sanitize.sh uses it.
#   -DPLACECOVER_FUZZ=ON                      libFuzzer harnesses in fuzz/ (clang only): every
#                                             target gets -fsanitize=fuzzer-no-link (coverage
#                                             feedback) and PLACECOVER_SANITIZE defaults to
#                                             address,undefined. scripts/fuzz.sh uses it.

set(PLACECOVER_SANITIZE "" CACHE STRING
    "Sanitizers for every project target: a comma list for -fsanitize= (e.g. address,undefined)")
option(PLACECOVER_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)

if(PLACECOVER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLACECOVER_FUZZ needs clang (libFuzzer), e.g. "
                        "-DCMAKE_CXX_COMPILER=clang++-14; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(PLACECOVER_SANITIZE STREQUAL "")
    set(PLACECOVER_SANITIZE "address,undefined" CACHE STRING
        "Sanitizers for every project target: a comma list for -fsanitize=" FORCE)
  endif()
endif()

if(NOT PLACECOVER_SANITIZE STREQUAL "")
  # Accept "address;undefined" (a CMake list) as well as the documented comma form.
  string(REPLACE ";" "," _placecover_sanitize "${PLACECOVER_SANITIZE}")
  string(REPLACE " " "" _placecover_sanitize "${_placecover_sanitize}")
  if(NOT _placecover_sanitize MATCHES "^[a-z0-9_-]+(,[a-z0-9_-]+)*$")
    message(FATAL_ERROR "PLACECOVER_SANITIZE: expected a comma list of sanitizer names such as "
                        "address,undefined, got '${PLACECOVER_SANITIZE}'")
  endif()
  set(_placecover_sanitize_flags -fsanitize=${_placecover_sanitize} -fno-omit-frame-pointer
                                 -fno-sanitize-recover=undefined)
  include(CheckCXXSourceCompiles)
  string(MAKE_C_IDENTIFIER "PLACECOVER_SANITIZE_WORKS_${_placecover_sanitize}" _placecover_check)
  set(CMAKE_REQUIRED_FLAGS "${_placecover_sanitize_flags}")
  string(REPLACE ";" " " CMAKE_REQUIRED_FLAGS "${CMAKE_REQUIRED_FLAGS}")
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=${_placecover_sanitize})
  check_cxx_source_compiles("int main() { return 0; }" ${_placecover_check})
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT ${_placecover_check})
    message(FATAL_ERROR "PLACECOVER_SANITIZE=${PLACECOVER_SANITIZE}: ${CMAKE_CXX_COMPILER} cannot "
                        "build and link a program with -fsanitize=${_placecover_sanitize} "
                        "(ASan/UBSan runtimes: libasan8/libubsan1 for g++, "
                        "libclang-rt-14-dev for clang)")
  endif()
  add_compile_options(${_placecover_sanitize_flags})
  add_link_options(-fsanitize=${_placecover_sanitize})
  message(STATUS "placecover: sanitizers ${_placecover_sanitize} on every project target")
endif()

if(PLACECOVER_FUZZ)
  # Coverage feedback in every project library (except what fuzz/coverage_ignorelist.txt names:
  # numeric code and library templates); the harnesses link libFuzzer (fuzz/).
  # The list's hash in the command line makes every object depend on the list's content.
  set(_placecover_ignorelist ${PROJECT_SOURCE_DIR}/fuzz/coverage_ignorelist.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_placecover_ignorelist})
  file(MD5 ${_placecover_ignorelist} _placecover_ignorelist_md5)
  string(SUBSTRING ${_placecover_ignorelist_md5} 0 12 _placecover_ignorelist_md5)
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${_placecover_ignorelist}
                      -DPLACECOVER_FUZZ_IGNORELIST=${_placecover_ignorelist_md5})
  add_link_options(-fsanitize=fuzzer-no-link)
  message(STATUS "placecover: libFuzzer instrumentation on every project target")
endif()
