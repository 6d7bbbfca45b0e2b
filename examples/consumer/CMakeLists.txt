# A user's own project built against an installed sedrock: find_package(sedrock) and link.
cmake_minimum_required(VERSION 3.20)
project(sedrock_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(sedrock 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sedrock::dem sedrock::voxel sedrock::analysis sedrock::stages)
