# Target test suite (cortex-m4 preset): every firmware unit test of tests/fw_*/ built for the
# board and run under QEMU through CMAKE_CROSSCOMPILING_EMULATOR, plus the target-only tests
# of this folder. New tests/fw_* folders join by themselves (glob).
get_property(OA_TARGET_TEST_LIBS GLOBAL PROPERTY OA_BOARD_TEST_LIBS)
get_property(OA_TARGET_TEST_LINK_OPTIONS GLOBAL PROPERTY OA_BOARD_TEST_LINK_OPTIONS)
if(NOT OA_TARGET_TEST_LIBS)
	message(FATAL_ERROR "board ${OA_TARGET_BOARD} provides no test start-up (OA_BOARD_TEST_LIBS)")
endif()

set(OA_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests)
add_subdirectory(${OA_TESTS_DIR}/unit ${CMAKE_CURRENT_BINARY_DIR}/unit)
file(GLOB fw_dirs LIST_DIRECTORIES true RELATIVE ${OA_TESTS_DIR} ${OA_TESTS_DIR}/fw_*)
list(SORT fw_dirs)
foreach(dir IN LISTS fw_dirs)
	if(IS_DIRECTORY ${OA_TESTS_DIR}/${dir} AND EXISTS ${OA_TESTS_DIR}/${dir}/CMakeLists.txt)
		add_subdirectory(${OA_TESTS_DIR}/${dir} ${CMAKE_CURRENT_BINARY_DIR}/${dir})
	endif()
endforeach()

# Self-tests of the runner and the board's fault path: they must fail, in the way matched here.
foreach(case IN ITEMS 1 2)
	add_executable(target_selftest_${case} target_selftest.c)
	target_compile_definitions(target_selftest_${case} PRIVATE TARGET_SELFTEST_CASE=${case})
	target_link_libraries(target_selftest_${case} PRIVATE oa_test ${OA_TARGET_TEST_LIBS})
	target_link_options(target_selftest_${case} PRIVATE ${OA_TARGET_TEST_LINK_OPTIONS})
endforeach()
add_test(NAME target_check_eq_prints_64bit_values COMMAND target_selftest_1)
set_tests_properties(target_check_eq_prints_64bit_values PROPERTIES LABELS target TIMEOUT 60
	PASS_REGULAR_EXPRESSION
	"-9223372036854775808 != 9223372036854775807.*1 != 2.*0 passed, 1 failed")
add_test(NAME target_fault_exits_with_code_120 COMMAND target_selftest_2)
# The fault is escalated to HardFault (exception 3), reported on the semihosting console; the
# test must not get as far as the line after the faulting store.
set_tests_properties(target_fault_exits_with_code_120 PROPERTIES LABELS target TIMEOUT 60
	PASS_REGULAR_EXPRESSION "FAULT: exception 03" FAIL_REGULAR_EXPRESSION "still running")

# One scan of the benchmark frame on the target, checked against the Python reference
# (scan/scan_model.py wrote scan/scan_frame.h); tools/bench/scan_cost.sh counts its
# instructions. The same sources run on x86-64 and, built by SDCC, on the 8031 (mcs51/).
if(EXISTS ${PROJECT_SOURCE_DIR}/fw/include/core/oa/vision.h)
add_executable(target_scan scan/scan_main.c scan/scan_run.c)
target_include_directories(target_scan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scan)
target_link_libraries(target_scan PRIVATE oa_fw ${OA_TARGET_TEST_LIBS})
target_link_options(target_scan PRIVATE ${OA_TARGET_TEST_LINK_OPTIONS})
oa_fw_warnings(target_scan)
add_test(NAME target_scan_matches_reference COMMAND target_scan)
set_tests_properties(target_scan_matches_reference PROPERTIES LABELS target TIMEOUT 60
	PASS_REGULAR_EXPRESSION "matches the reference")
endif()

# The 8031's own budget: the vision core built by SDCC for the MCS-51 (a separate CMake
# project with its own toolchain, mcs51/) and one scan run on uCsim s51 as an 8031. The test
# prints the cycle count and the time at 12 MHz; it fails when the result differs from the
# reference or the internal stack leaves the 8031's 128 bytes.
if(EXISTS ${PROJECT_SOURCE_DIR}/fw/include/core/oa/vision.h)
	find_program(OA_SDCC sdcc REQUIRED)
	find_program(OA_S51 s51 REQUIRED)
	include(ExternalProject)
	ExternalProject_Add(oa_mcs51
		SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/mcs51
		BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/mcs51
		CMAKE_ARGS --toolchain ${PROJECT_SOURCE_DIR}/tools/cmake/sdcc-mcs51.cmake
			   -DCMAKE_C_COMPILER=${OA_SDCC}
		INSTALL_COMMAND ""
		BUILD_ALWAYS ON)
	ExternalProject_Add_Step(oa_mcs51 fw51_all
		COMMAND sh -c "rm -f fw51_all.mem fw51_all.ihx && ${CMAKE_COMMAND} --build . --target fw51_all > fw51_all.log 2>&1 || echo 'mcs51: SDCC could not build fw51_all (all of fw/ but app.c), see fw51_all.log'"
		WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mcs51
		DEPENDEES build ALWAYS ON)
	add_test(NAME mcs51_scan_cycles
		 COMMAND ${CMAKE_COMMAND} -DS51=${OA_S51}
			 -DIHX=${CMAKE_CURRENT_BINARY_DIR}/mcs51/scan51.ihx
			 -DMEM=${CMAKE_CURRENT_BINARY_DIR}/mcs51/scan51.mem
			 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mcs51
			 -P ${CMAKE_CURRENT_SOURCE_DIR}/mcs51/run_s51.cmake)
	set_tests_properties(mcs51_scan_cycles PROPERTIES LABELS "target;mcs51" TIMEOUT 300)
	# The harness' 8031 timing model takes its default scan cost from this measurement.
	add_test(NAME mcs51_scan_cycles_are_the_timing_model_default
		 COMMAND ${CMAKE_COMMAND} -DS51=${OA_S51}
			 -DIHX=${CMAKE_CURRENT_BINARY_DIR}/mcs51/scan51.ihx
			 -DMEM=${CMAKE_CURRENT_BINARY_DIR}/mcs51/scan51.mem
			 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mcs51/timing
			 -DSCHEMA=${PROJECT_SOURCE_DIR}/sil/scenario/schema.json
			 -P ${CMAKE_CURRENT_SOURCE_DIR}/mcs51/run_s51.cmake)
	set_tests_properties(mcs51_scan_cycles_are_the_timing_model_default PROPERTIES
		LABELS "target;mcs51" TIMEOUT 300)
endif()

# The firmware image itself under QEMU: it offers the learning sequence on the semihosting
# console, takes 'Q' and 'C' from UART0, and with no motor-controller board and no digitiser
# on the bus (QEMU's PSRAM stands in for the external bus) it must end in the safe stop with
# the drives kept, never hang or run on. timeout ends QEMU, since main never returns.
if(TARGET oa_fw_mps2_an386)
	list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " oa_emulator)
	add_test(NAME board_image_without_motor_board_stops_safely
		 COMMAND sh -c "printf QC | timeout 5 ${oa_emulator} $<TARGET_FILE:oa_fw_mps2_an386> 2>&1")
	set_tests_properties(board_image_without_motor_board_stops_safely PROPERTIES
		LABELS target TIMEOUT 30 PASS_REGULAR_EXPRESSION
		"LEARNING SEQUENCE.*Learning Sequence Aborted.*FAULT: AGV STOPPED, DRIVES KEPT")
endif()

# The board's hardware watchdog (issue 14): QEMU's mps2-an386 emulates the CMSDK APB
# watchdog, its interrupt wired to the NMI. A loop that kicks it runs on; one that stops
# kicking traps in the NMI (exception 2) within the timeout, never runs on.
if(TARGET oa_fw_mps2_an386)
	get_property(oa_board_dir GLOBAL PROPERTY OA_BOARD_DIR)
	add_executable(target_watchdog watchdog_hang.c ${oa_board_dir}/board.c)
	target_include_directories(target_watchdog PRIVATE ${oa_board_dir} ${oa_board_dir}/startup)
	target_link_libraries(target_watchdog PRIVATE oa_fw ${OA_TARGET_TEST_LIBS})
	target_link_options(target_watchdog PRIVATE ${OA_TARGET_TEST_LINK_OPTIONS})
	oa_fw_warnings(target_watchdog)
	# -icount: the watchdog and the tick count emulated instructions (16 ns each), not host
	# time, so a host that stalls QEMU (a loaded machine) cannot trip it during the kicks.
	list(GET CMAKE_CROSSCOMPILING_EMULATOR 0 oa_qemu)
	add_test(NAME target_watchdog_traps_a_hung_loop
		 COMMAND ${oa_qemu} -M mps2-an386 -nographic -monitor none -icount shift=4,sleep=off
			 -semihosting-config enable=on,target=native
			 -kernel $<TARGET_FILE:target_watchdog>)
	set_tests_properties(target_watchdog_traps_a_hung_loop PROPERTIES LABELS target TIMEOUT 60
		PASS_REGULAR_EXPRESSION "kicked for 200000 us without a trap.*FAULT: exception 02"
		FAIL_REGULAR_EXPRESSION "still running")
endif()

# Cross-target golden replay: the vectors of tests/replay/vectors (a harness run of
# single_box_centre, and a synthetic scene on the harness' motor-board emulator) replayed
# through the firmware on the Cortex-M4 under QEMU; its output stream (scan results,
# avoidance decisions, PIA writes, serial bytes) must be byte-identical to the host's
# committed golden stream, and every output must be the recorded one. QEMU reads the vector
# through semihosting from the test's working directory. The stack probe also checks that no
# firmware step needs more than the 1 KiB stack the image reserves (ld/mps2_an386_fw.ld).
if(EXISTS ${PROJECT_SOURCE_DIR}/fw/include/app/oa/app.h)
	set(OA_REPLAY_DIR ${PROJECT_SOURCE_DIR}/tests/replay)
	add_executable(target_replay ${OA_REPLAY_DIR}/replay.c ${OA_REPLAY_DIR}/oa_vector.c
		       stack_probe_cortex_m.c)
	target_include_directories(target_replay PRIVATE ${OA_REPLAY_DIR})
	target_link_libraries(target_replay PRIVATE oa_fw ${OA_TARGET_TEST_LIBS})
	target_link_options(target_replay PRIVATE ${OA_TARGET_TEST_LINK_OPTIONS})
	oa_fw_warnings(target_replay)
	list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "|" oa_emulator_bar)
	foreach(v IN ITEMS synthetic harness_single_box)
		add_test(NAME target_replay_${v}_is_byte_identical_to_host
			 COMMAND ${CMAKE_COMMAND} "-DCMD=${oa_emulator_bar}|$<TARGET_FILE:target_replay>"
				 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/replay_${v}
				 -DVECTOR=${OA_REPLAY_DIR}/vectors/${v}/vector.tar.xz
				 -DEXPECTED=${OA_REPLAY_DIR}/vectors/${v}/expected.tar.xz
				 -DSTACK_LIMIT=1024 -P ${OA_REPLAY_DIR}/run_replay.cmake)
		set_tests_properties(target_replay_${v}_is_byte_identical_to_host PROPERTIES
				     LABELS "target;replay" TIMEOUT 600)
	endforeach()
endif()

# The budget is enforced by the image's linker script: a probe that with the start-up code
# needs more than the 16 KiB of flash, or more than the 3 KiB of RAM left beside the 1 KiB
# stack, must not link; the same probe inside the budget must.
get_property(oa_board_dir GLOBAL PROPERTY OA_BOARD_DIR)
set(oa_probe_cmd ${CMAKE_C_COMPILER} -mcpu=cortex-m4 -mthumb -Os -std=c99 -nostartfiles
    --specs=nano.specs -Wl,--gc-sections -I${oa_board_dir}/startup
    ${CMAKE_CURRENT_SOURCE_DIR}/budget_probe.c ${oa_board_dir}/startup/vectors.c
    ${oa_board_dir}/startup/reset_bare.c ${oa_board_dir}/startup/semihost.c
    -L${oa_board_dir}/ld -T${oa_board_dir}/ld/mps2_an386_fw.ld)
add_test(NAME budget_link_rejects_flash_over_16k
	 COMMAND ${oa_probe_cmd} -DFLASH_BYTES=16384 -DRAM_BYTES=4
		 -o ${CMAKE_CURRENT_BINARY_DIR}/budget_flash.elf)
set_tests_properties(budget_link_rejects_flash_over_16k PROPERTIES LABELS target
	PASS_REGULAR_EXPRESSION "region .FLASH. overflowed")
add_test(NAME budget_link_rejects_ram_over_4k
	 COMMAND ${oa_probe_cmd} -DFLASH_BYTES=4 -DRAM_BYTES=3073
		 -o ${CMAKE_CURRENT_BINARY_DIR}/budget_ram.elf)
set_tests_properties(budget_link_rejects_ram_over_4k PROPERTIES LABELS target
	PASS_REGULAR_EXPRESSION "region .RAM. overflowed")
# The control: the same probe inside the budget links.
add_test(NAME budget_link_accepts_what_fits
	 COMMAND ${oa_probe_cmd} -DFLASH_BYTES=14336 -DRAM_BYTES=2048
		 -o ${CMAKE_CURRENT_BINARY_DIR}/budget_fits.elf)
set_tests_properties(budget_link_accepts_what_fits PROPERTIES LABELS target)
