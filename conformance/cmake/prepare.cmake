# conformance.prepare (CTest fixture setup): validate the scene registry and stamp the
# start of this run, so conf_report can tell results of this run from older ones.
# -DRUNNER=<conf_runner_osmesa> -DWORK=<work dir>
execute_process(COMMAND "${RUNNER}" --check-registry RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "conformance: the scene registry is invalid (see above)")
endif()
file(MAKE_DIRECTORY "${WORK}")
file(TOUCH "${WORK}/.run_start")
