# A project outside the tree that links the installed engine: find_package(rotorsim) -> rotorsim::rotorsim.
cmake_minimum_required(VERSION 3.25)
project(rotorsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rotorsim REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rotorsim::rotorsim)
