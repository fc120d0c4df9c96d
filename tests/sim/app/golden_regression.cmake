# The default suite against the golden references, as CI runs it (cmake -P, no shell):
# HEXBENCH = the program, SOURCE_DIR = the source tree, OUT = a results folder to replace.
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${HEXBENCH}" run scenarios --out "${OUT}" --jobs 2
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE run_status)
if(NOT run_status EQUAL 0)
  message(FATAL_ERROR "hexbench run exited with ${run_status}")
endif()
execute_process(COMMAND "${HEXBENCH}" compare "${OUT}" results/golden
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE compare_status)
if(NOT compare_status EQUAL 0)
  message(FATAL_ERROR "hexbench compare exited with ${compare_status}")
endif()
