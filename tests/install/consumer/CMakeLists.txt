# A C++ program that uses an installed golfdrive as a user's project would
# (tests/install/CMakeLists.txt builds it against a fresh install).
cmake_minimum_required(VERSION 3.22)
project(golfdrive_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(golfdrive 0.1 REQUIRED)
add_executable(carry carry.cpp)
target_link_libraries(carry PRIVATE golfdrive::ballflight golfdrive::impact)
