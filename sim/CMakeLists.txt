# hexbench::sim — the layers that use Simbody and yaml-cpp, one target each, used strictly
# downward (each names only what is below it):
#
#   python   the Python module hexbench._core (pybind11)       → app, model, config
#   app      the batch runner and the `hexbench` program      → kinds, report
#   kinds    scenario base, registry, one unit per kind        → calibration, rig, model, config, report
#   rig      drive trains, virtual test rig, statistics        → model
#   calibration  parameters fitted to measurements (Ceres)     → model    (Ceres, private)
#   model    the compliant Simbody model and its workspace     → config   (Simbody, private)
#   config   strict YAML and the hexapod as plain structs      → kinematics, hinge_model (yaml-cpp)
#   report   result tables, CSV, JSON record, golden, plots    → common   (nlohmann-json; no
#                                                                          Simbody, no yaml-cpp)
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(rig)
add_subdirectory(calibration)
add_subdirectory(report)
add_subdirectory(kinds)
add_subdirectory(app)
if(HEXBENCH_PYTHON)
  add_subdirectory(python)
endif()
