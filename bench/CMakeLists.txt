# Benchmarks: built on demand only (make bench, or -DFBCHART_BENCH=ON), never by make test.
# The runtime's objects are those fbchart is built from (the summary runs fbchart too).
find_package(benchmark REQUIRED)
add_executable(fbchart_bench bench_main.cpp)
target_include_directories(fbchart_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fbchart_bench PRIVATE runtime blocks benchmark::benchmark)
target_compile_definitions(fbchart_bench PRIVATE FBCHART_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 FBCHART_CLI="$<TARGET_FILE:fbchart>")
add_dependencies(fbchart_bench fbchart)  # the summary times `fbchart check` in a new process
