# Tests of the sim/ layers, one folder per layer.
add_subdirectory(config)
add_subdirectory(model)
add_subdirectory(rig)
add_subdirectory(calibration)
add_subdirectory(report)
add_subdirectory(kinds)
add_subdirectory(app)
