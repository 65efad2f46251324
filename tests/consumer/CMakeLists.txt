# A user's project: finds an installed lsgrain and links it.
cmake_minimum_required(VERSION 3.18)
project(lsgrain_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(lsgrain 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE lsgrain::lsgrain)
