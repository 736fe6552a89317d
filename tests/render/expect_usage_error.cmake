# `facecloner synth` with an unknown motion must exit 2 (usage), not 0 or 1.
execute_process(COMMAND ${EXE} synth --motion no-such-motion --out unused RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got '${rc}': ${err}")
endif()
if(NOT err MATCHES "neither a built-in motion")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
