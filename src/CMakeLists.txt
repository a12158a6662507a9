# The libraries, one per layer, so that the linker enforces the layering the includes follow:
#   pdw::core   gene table, configs, genomes, input errors, atomic files      (no physics)
#   pdw::model  body model, Evaluation, limit cycle, trajectory files         (no ODE: render links this)
#   pdw::sim    the ODE simulation and the one evaluation road (sim/evaluate)
#   pdw::evo    the search algorithms (GA, CMA-ES) behind one seam, threaded evaluation, run directory
#   pdw::analysis  fixed points, Floquet multipliers, continuation of a stride map (no ODE)
# render/ and reports/ build on these; the `pdw` application (src/cli/) is the only target that
# sees them all.
add_library(pdw_core
  core/input_error.cpp
  core/genes.cpp
  core/config.cpp
  core/genome.cpp
  core/input_file.cpp
  util/atomic_file.cpp
)
add_library(pdw::core ALIAS pdw_core)
target_include_directories(pdw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdw_core PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp pdw_options)

add_library(pdw_model
  sim/body_model.cpp
  sim/evaluation.cpp
  sim/limit_cycle.cpp
  sim/gait.cpp
  sim/trajectory.cpp
)
add_library(pdw::model ALIAS pdw_model)
target_link_libraries(pdw_model PUBLIC pdw::core Eigen3::Eigen PRIVATE pdw_options)

add_library(pdw_sim
  sim/walker_spec.cpp
  sim/ode_support.cpp
  sim/springs.cpp
  sim/step_counter.cpp
  sim/foot_sensor.cpp
  sim/body_layout.cpp
  sim/ode_walker.cpp
  sim/metrics.cpp
  sim/simulation.cpp
  sim/evaluate.cpp
  sim/noise.cpp
  sim/trajectory_recorder.cpp
)
add_library(pdw::sim ALIAS pdw_sim)
target_link_libraries(pdw_sim PUBLIC pdw::model PkgConfig::ODE PRIVATE pdw_options)

add_library(pdw_evo
  evo/operators.cpp
  evo/population.cpp
  evo/evaluator.cpp
  evo/trial_batch.cpp
  evo/run_format.cpp
  evo/algorithm_state.cpp
  evo/run_directory.cpp
  evo/evolution.cpp
  evo/map_elites.cpp
  evo/archive_csv.cpp
  evo/map_elites_search.cpp
  evo/cmaes.cpp
  evo/search_algorithm.cpp
  evo/ga_search.cpp
  evo/cmaes_search.cpp
  evo/portfolio_search.cpp
  evo/refine_batch.cpp
)
add_library(pdw::evo ALIAS pdw_evo)
target_link_libraries(pdw_evo PUBLIC pdw::sim Eigen3::Eigen Threads::Threads PRIVATE pdw_options)

add_subdirectory(mpi)  # pdw::mpi: the launcher's environment and, when MPI is found, the MPI backend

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
# NOTE: the same include root as pdw_core (src/), for "analysis/..." and the header-only evo/random.hpp
# and util/parallel_indices.hpp; it does not link pdw_core.
target_include_directories(pdw_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdw_analysis
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE pdw_options)

# pdw::walker_analysis: the simulated walker as a stride map (reduced coordinates at foot A's
# touchdown, re-simulated from a saved state) and the whole analysis of a body that `pdw analyze`
# prints (docs/analysis.md). Joins pdw::sim to pdw::analysis; neither knows the other.
add_library(pdw_walker_analysis
  walker_analysis/walker_section.cpp
  walker_analysis/walker_stride_map.cpp
  walker_analysis/walker_analysis.cpp
  walker_analysis/trial_codec.cpp
)
add_library(pdw::walker_analysis ALIAS pdw_walker_analysis)
# pdw::evo for the evaluation backend that runs the robustness trials (threads or MPI ranks).
target_link_libraries(pdw_walker_analysis PUBLIC pdw::sim pdw::analysis pdw::evo PRIVATE pdw_options)

# pdw::refine: evolution.refine_launch's optimiser (docs/search.md, "Refining the launch"): NLopt's
# BOBYQA over a body's launch genes against the return error in the gait analysis's section. The
# evaluator (pdw::evo) hands it work as a trial kind by name, so evo does not link it.
# NOTE: NLopt::nlopt, the C library: nlopt.hpp is a header-only wrapper of its C interface.
find_package(NLopt REQUIRED CONFIG)
add_library(pdw_refine refine/launch_refinement.cpp refine/champion_certification.cpp)
add_library(pdw::refine ALIAS pdw_refine)
target_link_libraries(pdw_refine PUBLIC pdw::walker_analysis pdw::evo PRIVATE NLopt::nlopt pdw_options)
