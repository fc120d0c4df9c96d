# A project of the controls group's kind: hexbench's kinematics and compliant model in its own
# C++ program, found as an installed package.
cmake_minimum_required(VERSION 3.16)
project(hexbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hexbench 0.1 REQUIRED CONFIG)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE hexbench::kinematics hexbench::model hexbench::config)
