cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo with line tables only (-g1): backtraces, perf and callgrind still
# name functions and lines, and the build takes about a third less time than with -g
# (it is built twice in CI). Cached before project(), which then leaves it alone.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "flags of a RelWithDebInfo build")
project(fbchart VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# libmatio writes trace.mat (--format mat); Debian ships no CMake config for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# librsvg and cairo render a plot's SVG as PNG or PDF (--plot-format): the SVG drawn once. Their
# headers only: runtime/io/plot_raster.cpp loads the libraries when a run asks for PNG or PDF, so
# fbchart does not map librsvg's 40 MB of dependencies at every start (or under a memory limit).
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo-pdf cairo-png)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# engine: model, loader, compiler, scheduler. Knows no block type by name.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(engine STATIC ${ENGINE_SOURCES})
target_include_directories(engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine PUBLIC fmt::fmt PRIVATE pugixml::pugixml)
target_compile_definitions(engine PUBLIC FBCHART_VERSION="${PROJECT_VERSION}")
# Native charts (engine/native.cpp) are built at run time with the compiler and
# optimisation flags of this build, so they compute the same bits as the
# interpreter; the block headers they include come from this source tree.
string(TOUPPER "${CMAKE_BUILD_TYPE}" FBCHART_BUILD_TYPE)
set(FBCHART_NATIVE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${FBCHART_BUILD_TYPE}}")
string(REGEX REPLACE "(^| )-g[0-9]*( |$)" " " FBCHART_NATIVE_FLAGS "${FBCHART_NATIVE_FLAGS}")
string(STRIP "${FBCHART_NATIVE_FLAGS}" FBCHART_NATIVE_FLAGS)
# Installed, they are under share/fbchart/include, found from the binary's place (engine/native.cpp).
include(GNUInstallDirs)
set(FBCHART_INCLUDE_DESTINATION "${CMAKE_INSTALL_DATADIR}/fbchart/include")
file(RELATIVE_PATH FBCHART_INSTALLED_INCLUDE "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${FBCHART_INCLUDE_DESTINATION}")
# The flags every compile of native code adds (besides -shared when it links).
set(FBCHART_NATIVE_FIXED_FLAGS -std=c++20 -fPIC -fvisibility=hidden -fvisibility-inlines-hidden -fno-math-errno)
list(JOIN FBCHART_NATIVE_FIXED_FLAGS " " FBCHART_NATIVE_FIXED_FLAGS_TEXT)
# Every header native code may include, precompiled with the compiler and flags it is compiled
# with: a compile of generated code then reads them in about 0.2 s instead of parsing them in 0.7
# (each file of a large chart's code, and the whole build of a small one).
set(FBCHART_PCH_DIR "${CMAKE_CURRENT_BINARY_DIR}/native_pch")
file(GLOB FBCHART_NATIVE_HEADERS CONFIGURE_DEPENDS blocks/*.hpp)
set(pch_text "// Every header fbchart's native code may include (CMakeLists.txt): generated, do not edit.\n#include <cstddef>\n#include <cstdint>\n#include \"engine/native_frame.hpp\"\n")
foreach(h ${FBCHART_NATIVE_HEADERS})
  file(RELATIVE_PATH h_rel "${CMAKE_CURRENT_SOURCE_DIR}" "${h}")
  string(APPEND pch_text "#include \"${h_rel}\"\n")
endforeach()
file(CONFIGURE OUTPUT "${FBCHART_PCH_DIR}/fbchart_native.hpp" CONTENT "${pch_text}")
separate_arguments(native_flags_list UNIX_COMMAND "${FBCHART_NATIVE_FLAGS}")
file(GLOB_RECURSE FBCHART_ALL_HEADERS CONFIGURE_DEPENDS engine/*.hpp blocks/*.hpp)
add_custom_command(OUTPUT "${FBCHART_PCH_DIR}/fbchart_native.hpp.gch"
  COMMAND "${CMAKE_CXX_COMPILER}" ${native_flags_list} ${FBCHART_NATIVE_FIXED_FLAGS} "-I${CMAKE_CURRENT_SOURCE_DIR}"
          -x c++-header fbchart_native.hpp -o fbchart_native.hpp.gch
  WORKING_DIRECTORY "${FBCHART_PCH_DIR}"
  DEPENDS "${FBCHART_PCH_DIR}/fbchart_native.hpp" ${FBCHART_ALL_HEADERS}
  COMMENT "Precompiling the headers of native code" VERBATIM)
add_custom_target(native_pch ALL DEPENDS "${FBCHART_PCH_DIR}/fbchart_native.hpp.gch")
add_dependencies(engine native_pch)
set_property(SOURCE engine/native.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FBCHART_NATIVE_CXX="${CMAKE_CXX_COMPILER}" FBCHART_NATIVE_FLAGS="${FBCHART_NATIVE_FLAGS}"
  FBCHART_NATIVE_FIXED_FLAGS="${FBCHART_NATIVE_FIXED_FLAGS_TEXT}" FBCHART_PCH_DIR="${FBCHART_PCH_DIR}"
  FBCHART_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" FBCHART_INSTALLED_INCLUDE="${FBCHART_INSTALLED_INCLUDE}")
target_link_libraries(engine PUBLIC ${CMAKE_DL_LIBS})

# blocks: every block type registers itself from its own file, so this is an
# OBJECT library: a static archive would let the linker drop the registrations.
file(GLOB_RECURSE BLOCK_SOURCES CONFIGURE_DEPENDS blocks/*.cpp)
add_library(blocks OBJECT ${BLOCK_SOURCES})
target_link_libraries(blocks PUBLIC engine Eigen3::Eigen)

# runtime: traces, reports and the CLI's commands, shared by fbchart and the
# tests. Commands register themselves too, hence OBJECT.
file(GLOB_RECURSE RUNTIME_SOURCES CONFIGURE_DEPENDS runtime/*.cpp)
list(FILTER RUNTIME_SOURCES EXCLUDE REGEX "runtime/cli/main\\.cpp$")
list(FILTER RUNTIME_SOURCES EXCLUDE REGEX "runtime/fmi/fmu_slave\\.cpp$")
add_library(runtime OBJECT ${RUNTIME_SOURCES})
target_link_libraries(runtime PUBLIC engine CLI11::CLI11 Eigen3::Eigen PRIVATE pugixml::pugixml PkgConfig::MATIO)
target_include_directories(runtime SYSTEM PRIVATE ${RSVG_INCLUDE_DIRS})
# The C# that fbchart writes into the programs it generates lives in files of its own
# (runtime/port/*.cs), embedded as C++ raw strings: <build>/generated/NAME.cs.inc holds R"FBCS(...)FBCS".
file(GLOB FBCHART_CS_SOURCES CONFIGURE_DEPENDS runtime/port/*.cs)
foreach(cs ${FBCHART_CS_SOURCES})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cs})
  file(READ ${cs} cs_text)
  get_filename_component(cs_name ${cs} NAME)
  file(WRITE ${CMAKE_BINARY_DIR}/generated/${cs_name}.inc.tmp "R\"FBCS(${cs_text})FBCS\"\n")
  configure_file(${CMAKE_BINARY_DIR}/generated/${cs_name}.inc.tmp ${CMAKE_BINARY_DIR}/generated/${cs_name}.inc COPYONLY)
endforeach()
# The ST bodies of the DCC function blocks the PLCopen export declares (runtime/port/st/TYPE.st), in
# one table: <build>/generated/st_bodies.inc holds {"TYPE", R"FBST(...)FBST"}, ...
file(GLOB FBCHART_ST_SOURCES CONFIGURE_DEPENDS runtime/port/st/*.st)
set(st_table "")
foreach(st ${FBCHART_ST_SOURCES})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${st})
  file(READ ${st} st_text)
  get_filename_component(st_name ${st} NAME_WE)
  string(APPEND st_table "{\"${st_name}\", R\"FBST(${st_text})FBST\"},\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/generated/st_bodies.inc.tmp "${st_table}")
configure_file(${CMAKE_BINARY_DIR}/generated/st_bodies.inc.tmp ${CMAKE_BINARY_DIR}/generated/st_bodies.inc COPYONLY)
target_include_directories(runtime PRIVATE ${CMAKE_BINARY_DIR}/generated)
# fbchart --version: the commit (at every build), the compiler and the build type (native code's bits
# depend on both).
add_custom_target(fbchart_commit
  COMMAND "${CMAKE_COMMAND}" -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/fbchart_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/fbchart_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/fbchart_commit.hpp VERBATIM)
add_dependencies(runtime fbchart_commit)
set_property(SOURCE runtime/io/version.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  FBCHART_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" FBCHART_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

add_executable(fbchart runtime/cli/main.cpp)
target_link_libraries(fbchart PRIVATE runtime blocks)

# The binary of the FMUs fbchart exports (runtime/fmi, docs/fmi.md): the FMI 2.0 functions over the
# engine and the blocks, compiled again as position-independent code with fmt header-only and
# pugixml, libstdc++ and libgcc linked in statically, so the FMU needs nothing outside itself but
# the C library. Only the fmi2 functions are exported. It is put beside the fbchart binary.
add_library(fbchart_fmu SHARED ${ENGINE_SOURCES} ${BLOCK_SOURCES} runtime/fmi/fmu_slave.cpp
            runtime/fmi/fmu_model.cpp runtime/io/sha256.cpp)
set_target_properties(fbchart_fmu PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(fbchart_fmu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fbchart_fmu PRIVATE FMT_HEADER_ONLY FBCHART_VERSION="${PROJECT_VERSION}")
find_library(FBCHART_PUGIXML_STATIC NAMES libpugixml.a REQUIRED)
target_link_libraries(fbchart_fmu PRIVATE ${FBCHART_PUGIXML_STATIC} Eigen3::Eigen ${CMAKE_DL_LIBS}
                      -static-libstdc++ -static-libgcc -Wl,--no-undefined -Wl,--exclude-libs,ALL
                      -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/runtime/fmi/fmu_exports.map)
set_property(TARGET fbchart_fmu APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/fmi/fmu_exports.map)
add_dependencies(fbchart_fmu native_pch)
add_dependencies(fbchart fbchart_fmu)

# cmake --install BUILD --prefix PREFIX (make install): the binary, the headers its --native
# builds include, the shipped charts and the docs. The installed fbchart needs neither tree.
install(TARGETS fbchart RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir engine blocks)
  install(DIRECTORY ${dir}/ DESTINATION ${FBCHART_INCLUDE_DESTINATION}/${dir} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES "${FBCHART_PCH_DIR}/fbchart_native.hpp" "${FBCHART_PCH_DIR}/fbchart_native.hpp.gch"
        DESTINATION ${FBCHART_INCLUDE_DESTINATION})
install(DIRECTORY charts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fbchart/charts)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# Benchmarks (bench/, Google Benchmark): on demand only; make bench builds them in build-bench.
option(FBCHART_BENCH "build the benchmarks in bench/" OFF)
if(FBCHART_BENCH)
  add_subdirectory(bench)
endif()
