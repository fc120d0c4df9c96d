# hexbench::sim_rig — the paper's section 6 test rig: drive trains of the legs, the laser
# sensors (eq. 16) and the statistics of eqs. 17-27, on the compliant model.
add_library(hexbench_sim_rig
  drive_train.cc
  positioning_rig.cc
  reading_statistics.cc)
add_library(hexbench::sim_rig ALIAS hexbench_sim_rig)
target_include_directories(hexbench_sim_rig PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_rig PUBLIC hexbench::sim_model PRIVATE hexbench_warnings)
