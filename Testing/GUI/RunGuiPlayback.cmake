# Plays a recorded GUI session (XML events) in ParaView, fails on any failed event or image
# comparison, then runs CHECK in pvpython on what the session saved.
execute_process(
  COMMAND "${PARAVIEW}" --dr "--test-script=${PLAYBACK}" "--test-directory=${OUTPUT}" --exit
  RESULT_VARIABLE exit_code
  OUTPUT_VARIABLE log
  ERROR_VARIABLE log
  TIMEOUT 240)
file(WRITE "${OUTPUT}/${NAME}.log" "${log}")
if (NOT exit_code EQUAL 0 OR log MATCHES "event FAILED|Failed to find|Traceback")
  message(FATAL_ERROR "GUI playback failed (exit code ${exit_code}); log: ${OUTPUT}/${NAME}.log\n${log}")
endif ()
execute_process(
  COMMAND "${PVPYTHON}" "${CHECK}"
  RESULT_VARIABLE check_code
  TIMEOUT 240)
if (NOT check_code EQUAL 0)
  message(FATAL_ERROR "${CHECK} failed (exit code ${check_code})")
endif ()
