# Golden replay (README.md here): vectors recorded from harness runs, replayed through the
# firmware alone on the host (these tests) and on the Cortex-M4 under QEMU (tests/target);
# the output streams must be byte-identical to each vector's expected.out. Every vector lives
# in vectors/<name>/ as vector.tar.xz (replay.oav) and expected.tar.xz (expected.out).
set(OA_REPLAY_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(OA_REPLAY_VECTORS synthetic harness_single_box)
add_executable(oa_replay replay.c oa_vector.c stack_probe_none.c)
target_link_libraries(oa_replay PRIVATE oa_fw)
target_include_directories(oa_replay PRIVATE ${OA_REPLAY_DIR})
oa_fw_warnings(oa_replay)

foreach(v IN LISTS OA_REPLAY_VECTORS)
	add_test(NAME replay_${v}_host_output_is_golden
		 COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:oa_replay>
			 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/${v}
			 -DVECTOR=${OA_REPLAY_DIR}/vectors/${v}/vector.tar.xz
			 -DEXPECTED=${OA_REPLAY_DIR}/vectors/${v}/expected.tar.xz
			 -P ${OA_REPLAY_DIR}/run_replay.cmake)
	set_tests_properties(replay_${v}_host_output_is_golden PROPERTIES LABELS replay TIMEOUT 300)
endforeach()

# The replay must notice when the firmware and the recording part: one input of the vector
# changed (the operator's 'C' becomes 'X') makes the firmware act differently, and the
# replay must say DIVERGED and exit 1.
add_test(NAME replay_detects_a_changed_input
	 COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
		 -DVECTOR=${OA_REPLAY_DIR}/vectors/synthetic/vector.tar.xz
		 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/tampered -DREPLAY=$<TARGET_FILE:oa_replay>
		 -DRUN=${OA_REPLAY_DIR}/run_replay.cmake -P ${OA_REPLAY_DIR}/tamper.cmake)
set_tests_properties(replay_detects_a_changed_input PROPERTIES LABELS replay TIMEOUT 300)

set(update_cmds "")
if(TARGET sil_sim)
	# The synthetic-scene recorder: the harness's rig (the firmware on the sil board over the
	# motor-board emulator), frames from a fixed synthetic scene.
	add_executable(oa_record_vector record_vector.cpp oa_vector.c)
	target_link_libraries(oa_record_vector PRIVATE sil_sim)
	target_include_directories(oa_record_vector PRIVATE ${OA_REPLAY_DIR})
	oa_host_warnings(oa_record_vector)
	# oa/app.h names functions after their structs (oa_app_counts), which C++'s -Wshadow flags.
	target_compile_options(oa_record_vector PRIVATE -Wno-shadow)
	add_test(NAME replay_synthetic_vector_is_reproducible
		 COMMAND ${CMAKE_COMMAND} -DRECORD=$<TARGET_FILE:oa_record_vector>
			 -DVECTOR=${OA_REPLAY_DIR}/vectors/synthetic/vector.tar.xz
			 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/synthetic_fresh
			 -P ${OA_REPLAY_DIR}/reproduce.cmake)
	set_tests_properties(replay_synthetic_vector_is_reproducible PROPERTIES
			     LABELS replay TIMEOUT 300)
	list(APPEND update_cmds COMMAND ${CMAKE_COMMAND} -DRECORD=$<TARGET_FILE:oa_record_vector>
	     -DREPLAY=$<TARGET_FILE:oa_replay> -DDIR=${OA_REPLAY_DIR}/vectors/synthetic
	     -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/update_synthetic -P ${OA_REPLAY_DIR}/update.cmake)
endif()

if(TARGET sil_telemetry AND TARGET sil_sim AND TARGET oa-sil)
	# A vector from a real harness run: `oa-sil run --log` logs every firmware step's I/O
	# (OA_FW_IO); oa_vector_from_log turns the log into a vector.
	add_executable(oa_vector_from_log vector_from_log.cpp oa_vector.c)
	target_link_libraries(oa_vector_from_log PRIVATE sil_telemetry sil_sim)
	target_include_directories(oa_vector_from_log PRIVATE ${OA_REPLAY_DIR}
				   ${PROJECT_SOURCE_DIR}/sil)
	oa_host_warnings(oa_vector_from_log)
	# The committed vector is what the harness records today for its scenario, bit for bit.
	add_test(NAME replay_harness_single_box_vector_is_reproducible
		 COMMAND ${CMAKE_COMMAND} -DSIL=$<TARGET_FILE:oa-sil>
			 -DCONVERT=$<TARGET_FILE:oa_vector_from_log>
			 -DSCENARIO=${OA_REPLAY_DIR}/vectors/harness_single_box/scenario.json
			 -DVECTOR=${OA_REPLAY_DIR}/vectors/harness_single_box/vector.tar.xz
			 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/harness_single_box_fresh
			 -P ${OA_REPLAY_DIR}/reproduce.cmake)
	set_tests_properties(replay_harness_single_box_vector_is_reproducible PROPERTIES
			     LABELS "replay;sil" TIMEOUT 600)
	list(APPEND update_cmds COMMAND ${CMAKE_COMMAND} -DSIL=$<TARGET_FILE:oa-sil>
	     -DCONVERT=$<TARGET_FILE:oa_vector_from_log>
	     -DSCENARIO=${OA_REPLAY_DIR}/vectors/harness_single_box/scenario.json
	     -DREPLAY=$<TARGET_FILE:oa_replay> -DDIR=${OA_REPLAY_DIR}/vectors/harness_single_box
	     -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/update_harness -P ${OA_REPLAY_DIR}/update.cmake)
endif()

# After an intended change of the firmware's (or the harness') behaviour: re-record every
# vector and re-write its expected output; review the diff before committing.
if(update_cmds)
	add_custom_target(replay_vector_update ${update_cmds} VERBATIM)
endif()
