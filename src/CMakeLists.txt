# pdw::core: the gene table, configs, genomes and the ODE simulation. Everything else links it.
add_library(pdw_core
  core/input_error.cpp
  core/genes.cpp
  core/config.cpp
  core/genome.cpp
  sim/walker_spec.cpp
  sim/ode_support.cpp
  sim/springs.cpp
  sim/step_counter.cpp
  sim/limit_cycle.cpp
  sim/foot_sensor.cpp
  sim/evaluation.cpp
  sim/body_model.cpp
  sim/simulation.cpp
  sim/evaluate.cpp
  sim/trajectory.cpp
  util/atomic_file.cpp
  evo/operators.cpp
  evo/population.cpp
  evo/evaluator.cpp
  evo/run_directory.cpp
  evo/evolution.cpp
)
add_library(pdw::core ALIAS pdw_core)
target_include_directories(pdw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdw_core
  PUBLIC PkgConfig::ODE Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yaml-cpp pdw_options)

add_executable(pdw
  cli/main.cpp
  cli/simulate_command.cpp
  cli/evolve_command.cpp
  cli/render_command.cpp
  cli/report_command.cpp
)
target_link_libraries(pdw PRIVATE pdw::core CLI11::CLI11 pdw_options)
set_target_properties(pdw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(pdw PRIVATE pdw::reports)  # pdw report (reports/)

# pdw::analysis: fixed points, Floquet multipliers, continuation and robustness of a stride map
# (docs/analysis.md). It knows no ODE: the map is a callable, so it is tested on closed-form maps.
add_library(pdw_analysis
  analysis/stride_map.cpp
  analysis/fixed_point.cpp
  analysis/floquet.cpp
  analysis/continuation.cpp
  analysis/robustness.cpp
  analysis/analysis_json.cpp
  analysis/bifurcation_csv.cpp
)
add_library(pdw::analysis ALIAS pdw_analysis)
# NOTE: the same include root as pdw_core (src/), for "analysis/..." and the header-only evo/random.hpp;
# it does not link pdw_core.
target_include_directories(pdw_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdw_analysis
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE pdw_options)
