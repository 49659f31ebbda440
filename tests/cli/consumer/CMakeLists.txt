# A tiny downstream project: find_package(finerl) from an installed tree, train a few steps, evaluate.
cmake_minimum_required(VERSION 3.25)
project(finerl_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(finerl REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE finerl::train finerl::algo)
