# The Python module's tests (pytest, Debian's python3-pytest), one CTest test per file so that
# they run in parallel, each with its own temporary folder; and the example a user would write, run as it is given. Each test imports
# the module from ${PROJECT_BINARY_DIR}/python and compares with the hexbench program beside it.
set(python_environment
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  PYTHONDONTWRITEBYTECODE=1
  MPLBACKEND=Agg
  HEXBENCH_CLI=$<TARGET_FILE:hexbench>
  HEXBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR})
foreach(name kinematics model threads errors results)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${python_environment}" LABELS python)
endforeach()

add_test(NAME python.example
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/hinge_stiffness_study.py
                 --hexapod ${PROJECT_SOURCE_DIR}/scenarios/hexapod.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/example)
set_tests_properties(python.example PROPERTIES ENVIRONMENT "${python_environment}" LABELS python)

# The speed targets are checked by ./dev.sh bench; CTest runs the benchmark once, small (it times
# the C++ benchmark programs beside it).
if(HEXBENCH_BUILD_BENCHMARKS)
  add_test(NAME python.benchmark_smoke
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/bench/python_benchmark.py --smoke
                   --build ${PROJECT_BINARY_DIR} --scenarios ${PROJECT_SOURCE_DIR}/scenarios)
  set_tests_properties(python.benchmark_smoke PROPERTIES ENVIRONMENT "${python_environment}" LABELS python)
endif()
