# hexbench::sim_report — what a run writes: result tables (CSV, text, Markdown), the JSON record,
# golden comparison and update, plots, progress. No Simbody and no yaml-cpp.
add_library(hexbench_sim_report
  golden.cc
  plot.cc
  progress.cc
  record.cc
  report_page.cc
  results.cc)
add_library(hexbench::sim_report ALIAS hexbench_sim_report)
target_include_directories(hexbench_sim_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_report PUBLIC hexbench::common nlohmann_json::nlohmann_json PRIVATE hexbench_warnings)
