# A robot program that only knows the installed SDK package.
cmake_minimum_required(VERSION 3.20)
project(psoloc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(psoloc 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE psoloc::client)
