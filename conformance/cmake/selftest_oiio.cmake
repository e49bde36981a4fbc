# Negative control for the OpenImageIO cross-check in conf_report (harness self-test):
# one scene is checked into a private work dir, then conf_check's recorded counts (or the raw
# frame beside the PNG) are falsified; conf_report must refuse with "OIIO ...".
# -DCHECK=<conf_check> -DREPORT=<conf_report> -DREF=<runner> -DFGL=<runner> -DWORK=<dir> -DMODE=counts|raw
# [-DFGL_ENV=KEY=VALUE]
file(REMOVE_RECURSE "${WORK}")
set(args --scene light_ambient --work "${WORK}/work" --ref "${REF}" --fgl "${FGL}" --reps 1 --softpipe 0)
if(FGL_ENV)
  list(APPEND args --fgl-env "${FGL_ENV}" --fgl-label selftest)
endif()
execute_process(COMMAND "${CHECK}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "conf_check failed on the unaltered scene (${rc}): ${out}")
endif()
file(WRITE "${WORK}/scenes.list" "light_ambient\t96\t96\t1\t0\t0\t0\t0\tlighting\n")
set(res "${WORK}/work/light_ambient/result.txt")
if(MODE STREQUAL "counts")
  file(READ "${res}" txt)
  string(REGEX REPLACE "\nf0\\.cmp\\.max_delta=[0-9]+" "\nf0.cmp.max_delta=7" txt "${txt}")
  file(WRITE "${res}" "${txt}")
  set(expect "OIIO compare disagrees")
else()
  # the raw frame beside the PNG no longer matches it
  file(WRITE "${WORK}/work/light_ambient/fixedgl/f0.rgba" "not the pixels of f0.png")
  set(expect "does not round-trip through OIIO")
endif()
execute_process(COMMAND "${REPORT}" --list "${WORK}/scenes.list" --work "${WORK}/work" --out "${WORK}/report"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0 OR NOT out MATCHES "${expect}")
  message(FATAL_ERROR "conf_report accepted falsified data (exit ${rc}), expected '${expect}':\n${out}")
endif()
message(STATUS "conf_report refused the falsified ${MODE}: ok")
