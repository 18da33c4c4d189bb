cmake_minimum_required(VERSION 3.22)
project(nspg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NSPG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NSPG_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NSPG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Six sources per compiler run: Pinocchio's, Coal's and Eigen's headers and templates are parsed
# and instantiated once per batch instead of once per file, half the library's CPU time
# (docs/design.md, "Build"). OFF compiles file by file (and finds a file's missing include).
option(NSPG_UNITY_BUILD "Compile the library, the CLI and the Python module in batches" ON)
# The Python module (python/, nanobind): by default everywhere but in the sanitizer build.
if(NSPG_SANITIZE)
  option(NSPG_BUILD_PYTHON "Build the Python module and put it on .venv's path" OFF)
else()
  option(NSPG_BUILD_PYTHON "Build the Python module and put it on .venv's path" ON)
endif()

# The robotics libraries come from the project's virtual environment (cmeel wheels):
# pass its prefix as CMAKE_PREFIX_PATH (the Makefile does: `.venv/bin/cmeel cmake`).
set(Boost_NO_WARN_NEW_VERSIONS ON)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(pinocchio 4.1 REQUIRED)
find_package(coal 3.0 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(qpOASES 3.2 REQUIRED)
find_package(proxsuite 0.8 REQUIRED COMPONENTS proxsuite)
find_package(eiquadprog 1.3 REQUIRED)
# Debian's meshoptimizer (viewer mesh simplification) and cpp-httplib (`nspg view --serve`); the
# latter is a compiled library whose header must see the same CPPHTTPLIB_* options: pkg-config.
find_package(meshoptimizer REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(nspg_qpoases INTERFACE)
target_include_directories(nspg_qpoases SYSTEM INTERFACE ${qpOASES_INCLUDE_DIR})
target_link_libraries(nspg_qpoases INTERFACE ${qpOASES_LIBRARY})

# One copy of each library: refuse a Debian Eigen/Boost mixed with the wheels'.
foreach(dir IN ITEMS "${Eigen3_DIR}" "${pinocchio_DIR}" "${coal_DIR}")
  if(dir MATCHES "^/usr/")
    message(FATAL_ERROR "nspg: ${dir} comes from the system, not from the wheels in .venv. "
                        "Configure with -DCMAKE_PREFIX_PATH=$(.venv/bin/cmeel cmake).")
  endif()
endforeach()

find_path(NSPG_ROBOT_DATA_DIR
  NAMES example-robot-data/robots/centauro_description/urdf/centauro.urdf
  PATHS ${CMAKE_PREFIX_PATH} PATH_SUFFIXES share NO_DEFAULT_PATH)
if(NOT NSPG_ROBOT_DATA_DIR)
  message(FATAL_ERROR "nspg: example-robot-data not found under CMAKE_PREFIX_PATH")
endif()
message(STATUS "nspg: example-robot-data package directory: ${NSPG_ROBOT_DATA_DIR}")

# CoACD (convex decomposition of concave collision meshes): the C library of the pinned PyPI
# wheel `coacd` beside the cmeel prefix, loaded at run time (dlopen; the wheel has no header).
find_file(NSPG_COACD_LIBRARY lib_coacd.so PATHS ${CMAKE_PREFIX_PATH} PATH_SUFFIXES ../coacd
  NO_DEFAULT_PATH)
if(NOT NSPG_COACD_LIBRARY)
  message(FATAL_ERROR "nspg: coacd's lib_coacd.so not found beside CMAKE_PREFIX_PATH (pip coacd)")
endif()
# One spelling of the path on every configure (find_file's first result keeps `prefix/../coacd`,
# a re-configure gave the normalised one: the library's definitions changed and it all rebuilt).
get_filename_component(NSPG_COACD_FILE "${NSPG_COACD_LIBRARY}" REALPATH)
get_filename_component(NSPG_COACD_DIR "${NSPG_COACD_FILE}" DIRECTORY)
file(GLOB NSPG_COACD_DIST_INFO "${NSPG_COACD_DIR}/../coacd-*.dist-info")
string(REGEX MATCH "coacd-([0-9.]+)\\.dist-info" _ "${NSPG_COACD_DIST_INFO}")
set(NSPG_COACD_VERSION "${CMAKE_MATCH_1}")
message(STATUS "nspg: CoACD ${NSPG_COACD_VERSION}: ${NSPG_COACD_FILE}")

set(NSPG_WARNINGS -Wall -Wextra)
if(NSPG_SANITIZE)
  # -O1 -g1 (ASan's recommended level, line tables for its reports): a sanitized translation
  # unit compiles 2.4x faster than at -O2 -g (docs/testing.md), the largest part of CI's time.
  if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  endif()
  set(NSPG_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${NSPG_SANITIZER_FLAGS})
  # Eigen assumes malloc is not 16-byte aligned under ASan and switches to its own aligned
  # allocator; the prebuilt Pinocchio did not, and memory allocated there would be freed here
  # the other way. glibc's malloc is 16-byte aligned on x86-64 with or without ASan.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(${NSPG_SANITIZER_FLAGS})
endif()

# OMPL for the contact planner: Debian's libompl-dev 1.5.2 (the PyPI wheel ships no headers),
# built against Debian's Boost 1.74 while the wheels bring Boost 1.90. GCC skips -I/usr/include,
# so OMPL's translation units (src/planning/ompl_*.cpp, an object library of their own that sees
# neither Pinocchio nor Coal) get a private include folder holding only a link to Debian's Boost
# headers, searched first; no OMPL or Boost type crosses src/planning/stance_search.hpp.
find_path(NSPG_OMPL_INCLUDE_DIR ompl/config.h PATHS /usr/include/ompl-1.5 NO_DEFAULT_PATH)
find_library(NSPG_OMPL_LIBRARY NAMES ompl PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE} /usr/lib
  NO_DEFAULT_PATH)
set(NSPG_OMPL_BOOST_HEADERS /usr/include/boost)
if(NOT NSPG_OMPL_INCLUDE_DIR OR NOT NSPG_OMPL_LIBRARY OR NOT EXISTS ${NSPG_OMPL_BOOST_HEADERS}/version.hpp)
  message(FATAL_ERROR "nspg: Debian's OMPL 1.5 (libompl-dev) not found: run scripts/install-system-deps.sh")
endif()
file(STRINGS ${NSPG_OMPL_BOOST_HEADERS}/version.hpp _nspg_boost REGEX "define BOOST_LIB_VERSION")
if(NOT _nspg_boost MATCHES "\"1_74\"")
  message(FATAL_ERROR "nspg: libompl-dev 1.5.2 needs Debian's Boost 1.74 headers, found ${_nspg_boost}")
endif()
set(NSPG_OMPL_BOOST_DIR ${CMAKE_BINARY_DIR}/ompl-boost)
file(MAKE_DIRECTORY ${NSPG_OMPL_BOOST_DIR})
file(CREATE_LINK ${NSPG_OMPL_BOOST_HEADERS} ${NSPG_OMPL_BOOST_DIR}/boost SYMBOLIC)
message(STATUS "nspg: OMPL: ${NSPG_OMPL_LIBRARY} (headers ${NSPG_OMPL_INCLUDE_DIR}, Boost 1.74 via ${NSPG_OMPL_BOOST_DIR})")

# One concept per file; every .cpp under src/ belongs to the library, under apps/ to the CLI.
file(GLOB_RECURSE NSPG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(NSPG_EXCLUDE_SOURCES "" CACHE STRING "developer aid: regex of sources left out of this build")
if(NSPG_EXCLUDE_SOURCES)
  list(FILTER NSPG_SOURCES EXCLUDE REGEX "${NSPG_EXCLUDE_SOURCES}")
endif()
file(GLOB NSPG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
set(NSPG_OMPL_SOURCES ${NSPG_SOURCES})
list(FILTER NSPG_OMPL_SOURCES INCLUDE REGEX "/src/planning/ompl_[^/]*\\.cpp$")
list(FILTER NSPG_SOURCES EXCLUDE REGEX "/src/planning/ompl_[^/]*\\.cpp$")
add_library(nspg_ompl OBJECT ${NSPG_OMPL_SOURCES})
set_target_properties(nspg_ompl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(nspg_ompl SYSTEM BEFORE PRIVATE ${NSPG_OMPL_BOOST_DIR})
target_include_directories(nspg_ompl SYSTEM PRIVATE ${NSPG_OMPL_INCLUDE_DIR})
target_include_directories(nspg_ompl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nspg_ompl PRIVATE Eigen3::Eigen)
target_compile_options(nspg_ompl PRIVATE ${NSPG_WARNINGS})

add_library(nspg SHARED ${NSPG_SOURCES} $<TARGET_OBJECTS:nspg_ompl>)
add_library(nspg::nspg ALIAS nspg)
target_include_directories(nspg
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# libompl needs Debian's Boost 1.74 libraries, which export the same symbols as the wheels' 1.90
# ones: the first loaded serves everyone. libnspg names the wheels' Boost.Filesystem and
# Boost.Serialization first (direct dependencies load before libompl's), so Pinocchio and Coal
# bind to their own Boost; libompl's few calls into them (LightningDB/ThunderDB loading, the
# serialization registry, whose headers are the same in both) are never made by nspg or are
# ABI-identical. docs/design.md, "Contact planner".
target_link_libraries(nspg PRIVATE -Wl,--push-state,--no-as-needed Boost::filesystem
  Boost::serialization -Wl,--pop-state)
target_link_libraries(nspg PUBLIC Eigen3::Eigen PRIVATE pinocchio::pinocchio coal::coal tinyxml2::tinyxml2
  nspg_qpoases proxsuite::proxsuite eiquadprog::eiquadprog yaml-cpp nlohmann_json::nlohmann_json
  meshoptimizer::meshoptimizer PkgConfig::CPP_HTTPLIB ${NSPG_OMPL_LIBRARY} ${CMAKE_DL_LIBS})
target_compile_options(nspg PRIVATE ${NSPG_WARNINGS})
target_compile_definitions(nspg PRIVATE NSPG_ROBOT_DATA_DIR="${NSPG_ROBOT_DATA_DIR}"
                                        NSPG_OWN_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/robots"
                                        NSPG_VERSION="${PROJECT_VERSION}"
                                        NSPG_COACD_LIBRARY="${NSPG_COACD_FILE}"
                                        NSPG_COACD_VERSION="${NSPG_COACD_VERSION}")
# Installed binaries find the wheels' libraries in the venv they were built against.
get_filename_component(NSPG_WHEEL_LIBDIR "${pinocchio_DIR}/../.." ABSOLUTE)
set_target_properties(nspg PROPERTIES INSTALL_RPATH "$ORIGIN;${NSPG_WHEEL_LIBDIR}")

add_executable(nspg_cli ${NSPG_CLI_SOURCES})
set_target_properties(nspg_cli PROPERTIES OUTPUT_NAME nspg
                                          INSTALL_RPATH "$ORIGIN/../lib;${NSPG_WHEEL_LIBDIR}")
target_link_libraries(nspg_cli PRIVATE nspg nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(nspg_cli PRIVATE ${NSPG_WARNINGS})
# Every subcommand's file includes CLI11 and nlohmann-json (header-only): parsed once.
target_precompile_headers(nspg_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>
  <filesystem> <iostream> <string> <vector>)
target_compile_definitions(nspg_cli PRIVATE NSPG_VERSION="${PROJECT_VERSION}")

if(NSPG_UNITY_BUILD)
  set_target_properties(nspg nspg_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  # cpp-httplib includes <resolv.h>, whose `_res` macro breaks Pinocchio's headers after it.
  set_source_files_properties(src/viewer/static_server.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

include(GNUInstallDirs)
install(TARGETS nspg_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/nspg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The robots nspg ships (COMAN+), found by an installed library beside its lib/ folder.
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/nspg/robots)
include(cmake/nspg_package.cmake)  # find_package(nspg): the library exported as nspg::nspg

if(NSPG_BUILD_PYTHON)
  # The project's interpreter (.venv, where nanobind and the wheels are) unless one is given.
  if(NOT Python_EXECUTABLE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python)
    set(Python_EXECUTABLE ${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python)
  endif()
  add_subdirectory(python)
endif()
if(NSPG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NSPG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
