
find_package(benchmark REQUIRED)

# Renderer throughput at 720p: render alone and render + encode (docs/benchmarks.md, "## Renderer").
# It calls glFinish itself (BM_FrameStages720p), so it links OSMesa's GL entry points too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_OSMESA REQUIRED IMPORTED_TARGET osmesa)
# libavformat and libavcodec decode the encoder's file back for its PSNR (BM_ConvertAndEncode720p).
pkg_check_modules(BENCH_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE pdw::render pdw::evo benchmark::benchmark PkgConfig::BENCH_OSMESA
                      PkgConfig::BENCH_FFMPEG pdw_options)
target_compile_definitions(render_bench PRIVATE PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# tests/render/decoded_video.hpp: the MP4 decoder the renderer's tests use.
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Report build time of a 32 x 1200 run (docs/benchmarks.md, "## Reports").
add_executable(report_bench report_bench.cpp)
target_link_libraries(report_bench PRIVATE pdw::reports pdw::reports_synthetic benchmark::benchmark pdw_options)
target_compile_definitions(report_bench PRIVATE PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Simulation step cost against a bare ODE loop, and evaluations per second by worker count
# (docs/benchmarks.md, "## Simulation" and "## Evolution").
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE pdw::evo benchmark::benchmark pdw_options)
target_compile_definitions(sim_bench PRIVATE PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# What a batch of evolution runs found within one evaluation budget: certified walkers and runners
# (docs/benchmarks.md, "## Search comparison"; Makefile.experiments search-compare). A program, not
# a timing benchmark: it reads finished run directories.
add_executable(search_compare search_compare.cpp)
target_link_libraries(search_compare PRIVATE pdw::reports pdw::refine pdw::walker_analysis pdw::evo pdw_options)

# How stable a body's orbit can be made by its genes alone: Nelder-Mead (NLopt) on the largest
# multiplier (docs/search.md, "A running orbit, found by Newton"). An experiment program, like
# search_compare.
find_package(NLopt REQUIRED CONFIG)
add_executable(orbit_stabilizer orbit_stabilizer.cpp)
target_link_libraries(orbit_stabilizer PRIVATE pdw::walker_analysis pdw::evo NLopt::nlopt pdw_options)
# Its check: on the planar body whose running orbit has max |multiplier| 5.31, 40 evaluations lower
# it below 5 (measured: 2.93 at the 34th). Fails were the genes not applied to the map.
add_test(NAME OrbitStabilizer.LowersARunningOrbitsLargestMultiplier
         COMMAND orbit_stabilizer --config ${PROJECT_SOURCE_DIR}/tests/walker_analysis/data/planar_runner_transient.yaml
                 --genome ${PROJECT_SOURCE_DIR}/tests/walker_analysis/data/planar_runner_transient.json
                 --step 0.1 --evaluations 40)
set_tests_properties(OrbitStabilizer.LowersARunningOrbitsLargestMultiplier PROPERTIES
                     PASS_REGULAR_EXPRESSION "best max \\|multiplier\\| [0-4]\\.[0-9]+ after 40 evaluations")
# The same with CMA-ES, its samples on two threads (70 evaluations, 7 generations of 10; measured:
# 2.645 at the 69th, the same as on one thread). Fails were the samples' genes or costs mixed up.
add_test(NAME OrbitStabilizer.CmaesLowersARunningOrbitsLargestMultiplier
         COMMAND orbit_stabilizer --config ${PROJECT_SOURCE_DIR}/tests/walker_analysis/data/planar_runner_transient.yaml
                 --genome ${PROJECT_SOURCE_DIR}/tests/walker_analysis/data/planar_runner_transient.json
                 --optimizer cmaes --threads 2 --evaluations 70)
set_tests_properties(OrbitStabilizer.CmaesLowersARunningOrbitsLargestMultiplier PROPERTIES
                     PASS_REGULAR_EXPRESSION "best max \\|multiplier\\| [0-4]\\.[0-9]+ after 70 evaluations")
# Its check (bench/search_compare_test.sh): two copies of one short run named x_1 and x_s2, the second
# marked as stopped on a certified gait: one page group "x", and only the second's trace carried on
# to the budget.
add_test(NAME SearchCompare.GroupsBySeedlessNameAndCarriesACertifiedStopToTheBudget
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_compare_test.sh $<TARGET_FILE:pdw> $<TARGET_FILE:search_compare>
                 ${PROJECT_SOURCE_DIR})
# And bench/search_compare_half_step_test.sh: two runs of one fixed body each, the reference walker
# (certified at 1 and 0.5 ms) and the quick job's body 17403 (at 1 ms only), judged with and without
# --half-step, with --gait run and walk, and a run of three bodies judged on one thread and on three.
add_test(NAME SearchCompare.HalfStepJudgesAtBothStepsAsTheRunsCertificate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_compare_half_step_test.sh $<TARGET_FILE:pdw> $<TARGET_FILE:search_compare>
                 ${PROJECT_SOURCE_DIR})
# And bench/search_compare_quarter_step_test.sh: the paper setting's walker (certified at 1, 0.5 and
# 0.25 ms) and a grid cycle of the Froude-floor run (at 1 and 0.5 ms only), judged with --half-step
# and with --quarter-step.
add_test(NAME SearchCompare.QuarterStepJudgesAtThreeStepsAsTheRunsCertificate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_compare_quarter_step_test.sh $<TARGET_FILE:pdw> $<TARGET_FILE:search_compare>
                 ${PROJECT_SOURCE_DIR})
