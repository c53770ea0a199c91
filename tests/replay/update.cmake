# Re-records one vector (RECORD, or SIL + CONVERT + SCENARIO as in reproduce.cmake), replays it
# with REPLAY and writes DIR/vector.tar.xz and DIR/expected.tar.xz.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
if(DEFINED RECORD)
	execute_process(COMMAND ${RECORD} ${WORKDIR}/replay.oav RESULT_VARIABLE rc)
else()
	execute_process(COMMAND ${SIL} run ${SCENARIO} --out ${WORKDIR}/run --log ${WORKDIR}/run.lcmlog)
	execute_process(COMMAND ${CONVERT} ${WORKDIR}/run.lcmlog ${WORKDIR}/replay.oav
			RESULT_VARIABLE rc)
endif()
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "recording failed (${rc})")
endif()
execute_process(COMMAND ${REPLAY} WORKING_DIRECTORY ${WORKDIR} OUTPUT_FILE ${WORKDIR}/expected.out
		RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "the replay of the new vector is not identical to its recording")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cJf ${DIR}/vector.tar.xz replay.oav
		WORKING_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cJf ${DIR}/expected.tar.xz expected.out
		WORKING_DIRECTORY ${WORKDIR})
message(STATUS "updated ${DIR}")
