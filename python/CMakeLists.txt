# nspg._nspg, the nanobind module, and the nspg package around it (python/nspg/*.py).
# Built two ways, from the one library:
# - inside nspg's own build (NSPG_BUILD_PYTHON, the default outside the sanitizer build): the
#   target links the library being built, and the package is assembled in BUILD/python/nspg
#   (links to the .py files, the module beside them); `nspg.pth` in the virtual environment's
#   site-packages puts BUILD/python on its path, so `import nspg` works after `make build`;
# - on its own (a wheel: scikit-build-core, pyproject.toml with cmake.source-dir = python),
#   finding an installed or built nspg through find_package(nspg).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(nspg_python LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(nspg REQUIRED)
  set(NSPG_PYTHON_STANDALONE ON)
endif()

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir
  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _nspg_nb)
if(NOT _nspg_nb EQUAL 0)
  message(FATAL_ERROR "nspg: ${Python_EXECUTABLE} has no nanobind (requirements.txt: make venv), "
                      "or configure with -DNSPG_BUILD_PYTHON=OFF")
endif()
find_package(nanobind 3.1 CONFIG REQUIRED)

file(GLOB NSPG_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
nanobind_add_module(nspg_python NB_STATIC ${NSPG_BINDING_SOURCES})
set_target_properties(nspg_python PROPERTIES OUTPUT_NAME _nspg)
target_link_libraries(nspg_python PRIVATE nspg::nspg)
target_compile_definitions(nspg_python PRIVATE NSPG_VERSION="${PROJECT_VERSION}")
if(NSPG_WARNINGS)
  target_compile_options(nspg_python PRIVATE ${NSPG_WARNINGS})
endif()

if(NSPG_PYTHON_STANDALONE)
  # The wheel: the package's .py files and the module; libnspg found where it was found now.
  get_target_property(_nspg_lib nspg::nspg LOCATION)
  get_filename_component(_nspg_libdir "${_nspg_lib}" DIRECTORY)
  set_target_properties(nspg_python PROPERTIES INSTALL_RPATH "${_nspg_libdir}")
  install(TARGETS nspg_python LIBRARY DESTINATION nspg)
  return()
endif()

# The package in the build tree: BUILD/python/nspg/ with the sources linked and the module.
set(NSPG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(nspg_python PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${NSPG_PYTHON_DIR}/nspg)
file(MAKE_DIRECTORY ${NSPG_PYTHON_DIR}/nspg)
file(GLOB NSPG_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nspg/*.py)
foreach(f IN LISTS NSPG_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  file(CREATE_LINK ${f} ${NSPG_PYTHON_DIR}/nspg/${name} SYMBOLIC)
endforeach()
# `import nspg` in the interpreter found (the project's .venv): a path file in its
# site-packages naming the build's package folder.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('purelib'))"
  OUTPUT_VARIABLE NSPG_SITE_PACKAGES OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
file(WRITE ${NSPG_SITE_PACKAGES}/nspg.pth "${NSPG_PYTHON_DIR}\n")
message(STATUS "nspg: Python module in ${NSPG_PYTHON_DIR}/nspg, ${NSPG_SITE_PACKAGES}/nspg.pth")
