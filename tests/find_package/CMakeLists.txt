# A project of its own that uses an installed nspg through its CMake package
# (tests/find_package_test.sh configures it against a scratch install prefix).
cmake_minimum_required(VERSION 3.22)
project(nspg_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(nspg 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE nspg::nspg)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror)
