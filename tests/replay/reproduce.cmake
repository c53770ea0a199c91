# Records a vector again and checks it equals the committed one, bit for bit.
#   synthetic scene:  cmake -DRECORD=<oa_record_vector> -DVECTOR=<vector.tar.xz> -DWORKDIR=<dir>
#   harness run:      cmake -DSIL=<oa-sil> -DCONVERT=<oa_vector_from_log> -DSCENARIO=<json>
#                           -DVECTOR=<vector.tar.xz> -DWORKDIR=<dir>
#   then -P reproduce.cmake
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR}/committed)
if(DEFINED RECORD)
	execute_process(COMMAND ${RECORD} ${WORKDIR}/fresh.oav RESULT_VARIABLE rc)
else()
	execute_process(COMMAND ${SIL} run ${SCENARIO} --out ${WORKDIR}/run --log ${WORKDIR}/run.lcmlog
			RESULT_VARIABLE rc)
	if(rc EQUAL 0 OR rc EQUAL 1)
		execute_process(COMMAND ${CONVERT} ${WORKDIR}/run.lcmlog ${WORKDIR}/fresh.oav
				RESULT_VARIABLE rc)
	endif()
endif()
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "recording failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${VECTOR} WORKING_DIRECTORY ${WORKDIR}/committed)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORKDIR}/fresh.oav
		${WORKDIR}/committed/replay.oav RESULT_VARIABLE same)
if(NOT same EQUAL 0)
	message(FATAL_ERROR "the vector recorded now differs from ${VECTOR}: the firmware or the "
			    "harness changed behaviour. If intended, run the replay_vector_update "
			    "target and review the diff of the expected output.")
endif()
message(STATUS "recorded again: identical to ${VECTOR}")
