# cmake -DROOT=<repo> -DWORK=<dir> -DLAYER=core|drivers|app -DSRC=<probe.c> -DEXPECT=fail|pass
#       -DGENERATOR=<generator> -DCC=<C compiler> [-DTOOLCHAIN=<toolchain file>] -P run_probe.cmake
# Configures probe/ (the real fw/ tree plus SRC in layer LAYER) and builds oa_fw_<LAYER>.
# EXPECT=pass: configure and build must succeed. EXPECT=fail: configure must succeed and the
# build must fail on the header the probe names in its "probe-expects:" line (not found), so
# a build broken for any other reason does not count as the layering holding.
get_filename_component(probe_dir ${CMAKE_CURRENT_LIST_DIR}/probe ABSOLUTE)
file(REMOVE_RECURSE ${WORK})
set(toolchain "")
if(TOOLCHAIN)
	set(toolchain --toolchain ${TOOLCHAIN})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${probe_dir} -B ${WORK} -G ${GENERATOR} ${toolchain}
			-DCMAKE_C_COMPILER=${CC} -DOA_ROOT=${ROOT} -DPROBE_LAYER=${LAYER}
			-DPROBE_SRC=${SRC} -DOA_WERROR=ON
		RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
	message(FATAL_ERROR "probe project did not configure:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} --target oa_fw_${LAYER}
		RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(EXPECT STREQUAL "pass")
	if(NOT rc EQUAL 0)
		message(FATAL_ERROR "oa_fw_${LAYER} with ${SRC} should build but did not:\n${out}")
	endif()
	message(STATUS "oa_fw_${LAYER} with ${SRC} builds, as it should")
	return()
endif()
file(STRINGS ${SRC} expects REGEX "probe-expects: ")
string(REGEX REPLACE ".*probe-expects: ([^ ]+).*" "\\1" header "${expects}")
if(header STREQUAL "")
	message(FATAL_ERROR "${SRC} names no header in a 'probe-expects:' line")
endif()
if(rc EQUAL 0)
	message(FATAL_ERROR "oa_fw_${LAYER} with ${SRC} built, but ${header} must not be visible to the ${LAYER} layer")
endif()
string(FIND "${out}" "${header}: No such file" at)
if(at EQUAL -1)
	message(FATAL_ERROR "oa_fw_${LAYER} with ${SRC} failed, but not on ${header}:\n${out}")
endif()
message(STATUS "oa_fw_${LAYER} with ${SRC} fails on ${header}, as it should")
