# Runs the program built against Mesa and the one built against fixedgl for
# one scene and fails unless their outputs are byte-identical.
execute_process(COMMAND ${MESA_PROGRAM} ${SCENE} OUTPUT_FILE ${OUT_DIR}/mesa_${SCENE}.bin RESULT_VARIABLE rm)
execute_process(COMMAND ${FIXEDGL_PROGRAM} ${SCENE} OUTPUT_FILE ${OUT_DIR}/fixedgl_${SCENE}.bin RESULT_VARIABLE rf)
if(NOT rm EQUAL 0 OR NOT rf EQUAL 0)
  message(FATAL_ERROR "scene ${SCENE}: program failed (mesa ${rm}, fixedgl ${rf})")
endif()
file(SHA256 ${OUT_DIR}/mesa_${SCENE}.bin hm)
file(SHA256 ${OUT_DIR}/fixedgl_${SCENE}.bin hf)
file(SIZE ${OUT_DIR}/mesa_${SCENE}.bin size)
if(NOT hm STREQUAL hf OR size EQUAL 0)
  message(FATAL_ERROR "scene ${SCENE}: fixedgl's output differs from Mesa's (${size} bytes)")
endif()
message(STATUS "scene ${SCENE}: ${size} bytes identical")
