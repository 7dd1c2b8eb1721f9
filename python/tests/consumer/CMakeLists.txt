# A tiny project using an installed partsynth through its CMake package (test_install.py).
cmake_minimum_required(VERSION 3.20)
project(partsynth_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(partsynth 0.1 REQUIRED CONFIG)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE partsynth::partsynth)
