find_package(Catch2 REQUIRED)
include(Catch)

file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fbchart_tests ${TEST_SOURCES})
target_link_libraries(fbchart_tests PRIVATE runtime blocks Catch2::Catch2)
target_compile_definitions(fbchart_tests PRIVATE
  FBCHART_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FBCHART_BINARY="$<TARGET_FILE:fbchart>")
add_dependencies(fbchart_tests fbchart)
catch_discover_tests(fbchart_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
