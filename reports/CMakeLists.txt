# pdw::reports: the HTML report of evolution runs (figures through gnuplot, champion media through
# `pdw render`). It reads only run directories; the champion's gait figures re-simulate the champion
# from them through the one evaluation road and the walker analysis (champion_gait.cpp).
add_library(pdw_reports
  run_data.cpp
  figure_data.cpp
  escape.cpp
  gnuplot_script.cpp
  figures.cpp
  analysis_figures.cpp
  champion_gait.cpp
  process.cpp
  report.cpp
  search_summary.cpp
)
add_library(pdw::reports ALIAS pdw_reports)
# Headers are included as "reports/..." from the project root.
target_include_directories(pdw_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdw_reports PUBLIC pdw::evo pdw::walker_analysis PRIVATE nlohmann_json::nlohmann_json pdw_options)

# A synthetic run directory (any population x generations, deterministic), shared by the report tests
# and the report benchmark.
add_library(pdw_reports_synthetic synthetic_run.cpp)
add_library(pdw::reports_synthetic ALIAS pdw_reports_synthetic)
target_link_libraries(pdw_reports_synthetic PUBLIC pdw::reports PRIVATE nlohmann_json::nlohmann_json pdw_options)
