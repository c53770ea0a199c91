# Golden replay (README.md here): a vector recorded from a harness run, replayed through the
# firmware alone on the host (these tests) and on the Cortex-M4 under QEMU (tests/target); the
# output streams must be byte-identical to vectors/replay.out.
set(OA_REPLAY_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(oa_replay replay.c oa_vector.c stack_probe_none.c)
target_link_libraries(oa_replay PRIVATE oa_fw)
target_include_directories(oa_replay PRIVATE ${OA_REPLAY_DIR})
oa_fw_warnings(oa_replay)

add_test(NAME replay_host_output_is_golden
	 COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:oa_replay> -DWORKDIR=${OA_REPLAY_DIR}/vectors
		 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_host.out
		 -DEXPECTED=${OA_REPLAY_DIR}/vectors/replay.out -P ${OA_REPLAY_DIR}/run_replay.cmake)
set_tests_properties(replay_host_output_is_golden PROPERTIES LABELS replay TIMEOUT 300)

# The replay must notice when the firmware and the recording part: one input of the vector
# changed (the operator's 'C' becomes 'X') makes the firmware act differently, and the
# replay must say DIVERGED and exit 1.
add_test(NAME replay_detects_a_changed_input
	 COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DIN=${OA_REPLAY_DIR}/vectors/replay.oav
		 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/tampered -DREPLAY=$<TARGET_FILE:oa_replay>
		 -DRUN=${OA_REPLAY_DIR}/run_replay.cmake -P ${OA_REPLAY_DIR}/tamper.cmake)
set_tests_properties(replay_detects_a_changed_input PROPERTIES LABELS replay TIMEOUT 300)

if(TARGET sil_hw AND TARGET oa_board_sil)
	# The recorder: the harness' motor-board emulator and the sil board behind the firmware.
	add_executable(oa_record_vector record_vector.cpp oa_vector.c)
	target_link_libraries(oa_record_vector PRIVATE sil_hw oa_board_sil oa_fw)
	target_include_directories(oa_record_vector PRIVATE ${OA_REPLAY_DIR})
	oa_host_warnings(oa_record_vector)
	# oa/app.h names functions after their structs (oa_app_counts), which C++'s -Wshadow flags.
	target_compile_options(oa_record_vector PRIVATE -Wno-shadow)
	# The committed vector is what the harness records today, bit for bit.
	add_test(NAME replay_vector_is_reproducible_from_the_harness
		 COMMAND sh -c "$<TARGET_FILE:oa_record_vector> ${CMAKE_CURRENT_BINARY_DIR}/fresh.oav && ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/fresh.oav ${OA_REPLAY_DIR}/vectors/replay.oav")
	set_tests_properties(replay_vector_is_reproducible_from_the_harness PROPERTIES
			     LABELS replay TIMEOUT 300)
	# After an intended change of the firmware's I/O: re-record and re-write the golden.
	add_custom_target(replay_vector_update
		COMMAND oa_record_vector ${OA_REPLAY_DIR}/vectors/replay.oav
		COMMAND ${CMAKE_COMMAND} -E chdir ${OA_REPLAY_DIR}/vectors
			sh -c "$<TARGET_FILE:oa_replay> > replay.out"
		DEPENDS oa_record_vector oa_replay VERBATIM)
endif()
