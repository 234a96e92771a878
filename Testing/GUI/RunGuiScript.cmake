# Runs a Python script in the ParaView GUI and passes when the script wrote PASS to RESULT.
file(REMOVE "${RESULT}")
execute_process(
  COMMAND "${PARAVIEW}" "--script=${SCRIPT}" --exit
  RESULT_VARIABLE exit_code
  TIMEOUT 240)
if (NOT EXISTS "${RESULT}")
  message(FATAL_ERROR "the GUI script wrote no result (paraview exit code: ${exit_code})")
endif ()
file(READ "${RESULT}" report)
message(STATUS "${report}")
if (NOT report MATCHES "^PASS")
  message(FATAL_ERROR "GUI check failed: ${report}")
endif ()
