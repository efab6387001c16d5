# A user's project: the engine found as an installed package, nothing of this source tree.
cmake_minimum_required(VERSION 3.25)
project(visaccess_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(visaccess 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE visaccess::engine)
