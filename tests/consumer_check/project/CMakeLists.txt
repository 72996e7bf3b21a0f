# A stand-alone project that uses an INSTALLED mrpt_gbaram the way a user
# would. Built by ../RunConsumerCheck.cmake; not part of the main build.
cmake_minimum_required(VERSION 3.16)
project(gbaram_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mrpt_gbaram REQUIRED)

add_executable(consumer main.cpp)
target_compile_options(consumer PRIVATE -Wall -Wextra)
target_link_libraries(consumer PRIVATE mrpt_gbaram::mrpt_gbaram)
