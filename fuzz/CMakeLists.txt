# libFuzzer targets, a project of their own (clang only): `make fuzz` builds it
# in build-fuzz and runs the targets from a seed corpus. See docs/hardening.md.
cmake_minimum_required(VERSION 3.25)
project(fbchart_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer): cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

set(SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${SAN} -fsanitize=fuzzer-no-link)
add_link_options(${SAN})

# The engine and every block type (the compiler looks types up in the registry).
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${ROOT}/engine/*.cpp)
file(GLOB_RECURSE BLOCK_SOURCES CONFIGURE_DEPENDS ${ROOT}/blocks/*.cpp)
add_library(fuzz_engine OBJECT ${ENGINE_SOURCES} ${BLOCK_SOURCES})
target_include_directories(fuzz_engine PUBLIC ${ROOT})
target_compile_definitions(fuzz_engine PUBLIC FBCHART_VERSION="fuzz")
target_link_libraries(fuzz_engine PUBLIC fmt::fmt pugixml::pugixml Eigen3::Eigen ${CMAKE_DL_LIBS})
# engine/native.cpp builds charts with a compiler at run time; the targets never call it, but it
# must compile: the same definitions as the main build's.
set_property(SOURCE ${ROOT}/engine/native.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FBCHART_NATIVE_CXX="${CMAKE_CXX_COMPILER}" FBCHART_NATIVE_FLAGS="-O2" FBCHART_SOURCE_DIR="${ROOT}")

add_executable(chart_fuzzer chart_fuzzer.cpp)
target_link_libraries(chart_fuzzer PRIVATE fuzz_engine)
target_link_options(chart_fuzzer PRIVATE -fsanitize=fuzzer)

add_executable(value_fuzzer value_fuzzer.cpp)
target_link_libraries(value_fuzzer PRIVATE fuzz_engine)
target_link_options(value_fuzzer PRIVATE -fsanitize=fuzzer)
