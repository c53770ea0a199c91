# cmake -DCMD=<exe>[|<arg>...] -DWORKDIR=<dir> [-DVECTOR=<vector.tar.xz>]
#       [-DEXPECTED=<expected.tar.xz>] [-DEXPECT_RC=<n>] [-DEXPECT_MATCH=<regex>]
#       [-DSTACK_LIMIT=<bytes>] -P run_replay.cmake
# Unpacks VECTOR (replay.oav) and EXPECTED (expected.out) into WORKDIR, runs the golden replay
# there (CMD, '|'-separated, e.g. the QEMU command line and the ELF), its output stream into
# WORKDIR/replay.out, and fails unless the exit status is EXPECT_RC (0) and the stream equals
# expected.out byte for byte (then it names the first line that differs). With
# EXPECT_MATCH the output must match that regex instead (used by the tampered-vector test).
# With STACK_LIMIT, the deepest stack of one firmware step that a target's probe reports on
# stderr must not exceed that many bytes.
string(REPLACE "|" ";" cmd "${CMD}")
file(MAKE_DIRECTORY ${WORKDIR})
foreach(archive IN ITEMS ${VECTOR} ${EXPECTED})
	execute_process(COMMAND ${CMAKE_COMMAND} -E tar xf ${archive} WORKING_DIRECTORY ${WORKDIR}
			RESULT_VARIABLE rc)
	if(NOT rc EQUAL 0)
		message(FATAL_ERROR "cannot unpack ${archive}")
	endif()
endforeach()
set(OUT ${WORKDIR}/replay.out)
if(NOT DEFINED EXPECT_RC)
	set(EXPECT_RC 0)
endif()
execute_process(COMMAND ${cmd} WORKING_DIRECTORY ${WORKDIR} OUTPUT_FILE ${OUT}
		ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 600)
file(STRINGS ${OUT} last_lines REGEX "^replay: ")
message(STATUS "${last_lines}")
string(STRIP "${err}" err_text)
if(err_text)
	message(STATUS "${err_text}")
endif()
if(DEFINED STACK_LIMIT)
	if(NOT err MATCHES "deepest stack of one oa_app_step\\(\\): ([0-9]+) bytes")
		message(FATAL_ERROR "no stack measurement reported")
	endif()
	if(CMAKE_MATCH_1 GREATER STACK_LIMIT)
		message(FATAL_ERROR "a firmware step used ${CMAKE_MATCH_1} bytes of stack, more than "
				    "the ${STACK_LIMIT} the image reserves")
	endif()
	message(STATUS "stack: ${CMAKE_MATCH_1} of ${STACK_LIMIT} bytes")
endif()
if(NOT rc EQUAL EXPECT_RC)
	message(FATAL_ERROR "replay exited with ${rc}, expected ${EXPECT_RC}: ${last_lines} ${err}")
endif()
if(DEFINED EXPECT_MATCH)
	file(STRINGS ${OUT} matched REGEX "${EXPECT_MATCH}")
	if(NOT matched)
		message(FATAL_ERROR "replay output has no line matching '${EXPECT_MATCH}'")
	endif()
	message(STATUS "${matched}")
	return()
endif()
set(expected_out ${WORKDIR}/expected.out)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${expected_out} RESULT_VARIABLE same)
if(NOT same EQUAL 0)
	file(STRINGS ${OUT} a)
	file(STRINGS ${expected_out} b)
	list(LENGTH a na)
	list(LENGTH b nb)
	set(i 0)
	while(i LESS na AND i LESS nb)
		list(GET a ${i} la)
		list(GET b ${i} lb)
		if(NOT la STREQUAL lb)
			break()
		endif()
		math(EXPR i "${i} + 1")
	endwhile()
	math(EXPR line "${i} + 1")
	message(FATAL_ERROR "output stream ${OUT} differs from ${EXPECTED} at line ${line} "
			    "(${na} lines against ${nb})")
endif()
message(STATUS "output stream identical to ${EXPECTED}")
