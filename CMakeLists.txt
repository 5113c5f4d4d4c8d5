cmake_minimum_required(VERSION 3.22)
project(rovsim LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every binary in build/bin, where scripts/launch finds the five processes.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
option(ROVSIM_WERROR "Treat warnings as errors" OFF)
if(ROVSIM_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

enable_testing()
include(GoogleTest)

# Every library folder builds a DDS-free library first; the rovsim_dds library and the nodes
# (main.cpp) are the only targets that link Fast DDS.
foreach(dir idl common vehicle plant disturbance inject controller allocator monitor mcap foxglove sensors navigation sim tests benchmarks)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
