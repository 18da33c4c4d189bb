find_package(GTest REQUIRED)
include(GoogleTest)

# The cache folder of the tests (hulls, decompositions, self-collision matrices: made by nspg at
# run time, never committed). `make test-sanitize` points it at the Release build's, which
# `make test` has filled: the sanitizer run then pays no cold CoACD or matrix cost again. The
# cold paths themselves are tested with caches of their own (HullCache.*, *ColdAndWarm*).
set(NSPG_TEST_CACHE_DIR "${CMAKE_BINARY_DIR}/test-cache" CACHE PATH "NSPG_CACHE_DIR of the tests")

# Scheduling hints for ctest -j on a fresh clone (no cost data yet): the long programs start
# first (COST). docs/testing.md.
set(NSPG_TEST_COST_test_every_robot 300)
set(NSPG_TEST_COST_test_collision_geometry 200)
set(NSPG_TEST_COST_test_run 150)

# Under the sanitizers the test programs' own code at -O0 (what they test, libnspg and the CLI,
# stays at -O1 with the sanitizers): a sanitized test program compiles ~25 % faster
# (test_collision_checker 37 s against 50 s, docs/testing.md). In Release -O1 gains nothing.
set(NSPG_TEST_OPTIMIZATION)
if(NSPG_SANITIZE)
  set(NSPG_TEST_OPTIMIZATION -O0)
endif()

# What every test program is compiled and linked with.
function(nspg_test_flags target)
  target_link_libraries(${target} PRIVATE nspg GTest::gtest GTest::gtest_main pinocchio::pinocchio
    tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE ${NSPG_WARNINGS} ${NSPG_TEST_OPTIMIZATION} -Winvalid-pch)
  target_compile_definitions(${target} PRIVATE
    NSPG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NSPG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NSPG_PYTHON="${CMAKE_SOURCE_DIR}/.venv/bin/python"
    NSPG_CLI="$<TARGET_FILE:nspg_cli>")
endfunction()

# GoogleTest, Eigen, nlohmann-json and the standard library, parsed once for all the programs
# instead of once per program (~5 s of each program's compilation; docs/testing.md).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp "")
add_library(nspg_test_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_headers.cpp)
nspg_test_flags(nspg_test_headers)
target_precompile_headers(nspg_test_headers PRIVATE <gtest/gtest.h> <Eigen/Geometry>
  <nlohmann/json.hpp> <algorithm> <cmath> <filesystem> <fstream> <random> <sstream> <string>
  <vector>)

function(nspg_test name)
  add_executable(${name} ${ARGN})
  nspg_test_flags(${name})
  target_precompile_headers(${name} REUSE_FROM nspg_test_headers)
  # A GTEST_SKIP is reported by ctest as skipped, not passed (tests/allowed_skips.txt).
  set(extra)
  if(DEFINED NSPG_TEST_COST_${name})
    list(APPEND extra COST ${NSPG_TEST_COST_${name}})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES
    ENVIRONMENT "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR}"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ${extra})
endfunction()

# Each tests/test_*.cpp is one GoogleTest program.
file(GLOB NSPG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS NSPG_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  nspg_test(${name} ${src})
endforeach()

# The README's C++ example (examples/cpp/run_scenario.cpp, quoted there verbatim: the Readme
# test checks it), built against the library and run on a shipped scenario.
add_executable(example_run_scenario ${CMAKE_SOURCE_DIR}/examples/cpp/run_scenario.cpp)
target_link_libraries(example_run_scenario PRIVATE nspg::nspg)
target_compile_options(example_run_scenario PRIVATE ${NSPG_WARNINGS})
add_test(NAME Example.RunScenarioFromTheReadme
         COMMAND example_run_scenario scenarios/coman_stairs.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/example_run_scenario_out
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(Example.RunScenarioFromTheReadme PROPERTIES TIMEOUT 600
  ENVIRONMENT "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR}" PASS_REGULAR_EXPRESSION "wrote .*result.json")
add_test(NAME Readme.CppExampleIsTheBuiltOne COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_example.py)
# docs/*.schema.json's records are `nspg schema RECORD` (scripts/update_schemas.py writes them).
add_test(NAME Schema.ShippedFilesAreCurrent
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/update_schemas.py $<TARGET_FILE:nspg_cli> --check)

# Every #include against docs/design.md's layer order (and no private header of another module).
add_test(NAME Layers.IncludesFollowTheLayerOrder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)

# `cmake --install` gives a working `nspg` (run in the build's own scratch prefix).
add_test(NAME Install.InstalledCliRuns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Install.InstalledCliRuns PROPERTIES
  ENVIRONMENT "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR};LSAN_OPTIONS=detect_leaks=0")

# The browser viewer of a shipped scenario's result in headless Chromium, and `nspg view
# --serve` (tests/viewer_test.sh; needs viewer/node_modules: `make viewer-deps`).
foreach(scenario IN ITEMS centauro_corridor talos_stairs)
  if(EXISTS ${CMAKE_SOURCE_DIR}/scenarios/${scenario}.yaml)
    add_test(NAME Viewer.${scenario}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh ${CMAKE_BINARY_DIR} scenarios/${scenario}.yaml)
    set_tests_properties(Viewer.${scenario} PROPERTIES TIMEOUT 900 COST 250
      ENVIRONMENT "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR}")
  endif()
endforeach()

# Outside the sanitizer build (an installed library consumed by another project, and Python,
# which would need the sanitizers' runtime preloaded): find_package(nspg) and the bindings.
if(NOT NSPG_SANITIZE)
  add_test(NAME Install.FindPackageConsumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.sh ${CMAKE_BINARY_DIR}
                   "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(Install.FindPackageConsumer PROPERTIES TIMEOUT 300
    ENVIRONMENT "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR}")
endif()

# The Python package (pytest, tests/python/): against this build's module and `nspg`, not the
# sanitizer build's (NSPG_BUILD_PYTHON is off there).
if(NSPG_BUILD_PYTHON)
  set(NSPG_PYTEST_ENV "NSPG_CACHE_DIR=${NSPG_TEST_CACHE_DIR}"
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "NSPG_CLI=$<TARGET_FILE:nspg_cli>"
    "RAY_USAGE_STATS_ENABLED=0" "PYTHONDONTWRITEBYTECODE=1")
  foreach(suite IN ITEMS bindings plot distributed)
    add_test(NAME Python.${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${suite} PROPERTIES TIMEOUT 420 COST 100
      ENVIRONMENT "${NSPG_PYTEST_ENV}"
      SKIP_REGULAR_EXPRESSION "[0-9]+ skipped")
  endforeach()
endif()
