# hexbench._core, the Python module (pybind11), and the pure-Python rest of the package, laid out
# in ${PROJECT_BINARY_DIR}/python/hexbench so that PYTHONPATH=build/python imports it.
set(package_dir ${PROJECT_BINARY_DIR}/python/hexbench)

# NO_EXTRAS: no link-time optimization of the five binding units (it bought nothing measurable and
# GCC warns of its serial LTRANS jobs) and no stripping (symbols for debugging).
pybind11_add_module(hexbench_python NO_EXTRAS
  errors.cc
  hexapod_bindings.cc
  model_bindings.cc
  module.cc
  run_bindings.cc)
set_target_properties(hexbench_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(hexbench_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hexbench_python PRIVATE hexbench::sim_app hexbench::sim_model hexbench::sim_config hexbench_warnings)

set(package_sources __init__.py _errors.py results.py)
foreach(file ${package_sources})
  configure_file(hexbench/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Installed beside Debian's own Python packages for the prefix (/usr/local/lib/python3/dist-packages
# is on Debian's python3 path).
set(HEXBENCH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where `cmake --install` puts the hexbench package")
install(TARGETS hexbench_python LIBRARY DESTINATION ${HEXBENCH_PYTHON_INSTALL_DIR}/hexbench COMPONENT python)
list(TRANSFORM package_sources PREPEND hexbench/)
install(FILES ${package_sources} DESTINATION ${HEXBENCH_PYTHON_INSTALL_DIR}/hexbench COMPONENT python)
