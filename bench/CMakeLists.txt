
find_package(benchmark REQUIRED)

# Report build time of a 32 x 1200 run (docs/benchmarks.md, "## Reports").
add_executable(report_bench report_bench.cpp)
target_link_libraries(report_bench PRIVATE pdw::reports pdw::reports_synthetic benchmark::benchmark pdw_options)
