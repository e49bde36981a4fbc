# A user's project consuming an installed fixedgl through its CMake package.
cmake_minimum_required(VERSION 3.25)
project(fixedgl_consumer LANGUAGES CXX)
find_package(fixedgl 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fixedgl::fixedgl fixedgl::GL)
