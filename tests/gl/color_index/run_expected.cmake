# color_index_expected: the color_index example through Candela's OSMesa colour-index context,
# compared pixel for pixel with the reviewed expected image (Mesa 22 has no colour-index mode, so
# there is no Mesa oracle). Arguments: -DEXE= -DCOMPARE_EXE= -DEXPECTED= -DWORK_DIR=
file(MAKE_DIRECTORY "${WORK_DIR}")
set(actual "${WORK_DIR}/color_index_candela.png")
execute_process(COMMAND "${EXE}" "${actual}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "color_index_candela exited with ${rc}")
endif()
execute_process(COMMAND "${COMPARE_EXE}" "${EXPECTED}" "${actual}" --diff "${WORK_DIR}/diff.png"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "color_index_candela differs from ${EXPECTED} (diff: ${WORK_DIR}/diff.png)")
endif()
