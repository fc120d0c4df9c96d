# hexbench::sim_calibration — model parameters fitted to measurements with Ceres Solver
# (Levenberg–Marquardt, robust losses, covariance), identifiability and the D-optimal
# measurement plan. Ceres is private: calibration.h holds Eigen and the model's types only.
add_library(hexbench_sim_calibration calibration.cc)
add_library(hexbench::sim_calibration ALIAS hexbench_sim_calibration)
target_include_directories(hexbench_sim_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_sim_calibration PUBLIC hexbench::sim_model PRIVATE Ceres::ceres hexbench_warnings)
