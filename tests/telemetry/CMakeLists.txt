# Telemetry: sinks, log reader, conversions (gtest); tools and lcm-spy tests: tools/telemetry.cmake.
oa_add_gtest(telemetry_test SOURCES test_telemetry.cpp LIBS sil_telemetry LABELS "sil;telemetry")

# A synthetic telemetry stream through the real observer and sinks, for the tool tests that
# must not depend on a whole simulated run (lcm-spy decoding, oa-plot on every channel).
add_executable(oa_telemetry_demo telemetry_demo.cpp)
find_path(OA_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
target_include_directories(oa_telemetry_demo SYSTEM PRIVATE ${OA_CLI11_INCLUDE_DIR})
target_link_libraries(oa_telemetry_demo PRIVATE sil_telemetry)
oa_host_warnings(oa_telemetry_demo)
oa_add_gtest(telemetry_replay_test SOURCES test_replay.cpp LIBS sil_telemetry
	     LABELS "sil;telemetry")

# oa-sil run --log, then oa-sil replay of the log: identical; tampered copies: different.
add_test(NAME telemetry_replay_of_a_recorded_run_is_identical
	 COMMAND ${CMAKE_COMMAND} -E env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR}
		 ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh $<TARGET_FILE:oa-sil>
		 ${CMAKE_CURRENT_SOURCE_DIR}/replay_box.json
		 ${CMAKE_CURRENT_BINARY_DIR}/replay_run ${Python3_EXECUTABLE}
		 ${CMAKE_CURRENT_SOURCE_DIR}/tamper_log.py)
set_tests_properties(telemetry_replay_of_a_recorded_run_is_identical PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 900)
# The same through SAFE's final approach: its guidance readings are on the I/O tap too (the
# log of a run that reached the approach replayed as DIFFERENT before they were).
add_test(NAME telemetry_replay_through_the_final_approach_is_identical
	 COMMAND ${CMAKE_COMMAND} -E env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR}
		 ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh $<TARGET_FILE:oa-sil>
		 ${PROJECT_SOURCE_DIR}/sil/scenarios/issue13/wheel_mismatch.json
		 ${CMAKE_CURRENT_BINARY_DIR}/replay_approach ${Python3_EXECUTABLE}
		 ${CMAKE_CURRENT_SOURCE_DIR}/tamper_log.py)
set_tests_properties(telemetry_replay_through_the_final_approach_is_identical PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 900)

# The lcm-spy test's decoder: lcm-spy's own type database over the project's jar.
find_package(Java COMPONENTS Development REQUIRED)
set(spy_decode_dir ${CMAKE_CURRENT_BINARY_DIR}/spy_decode)
add_custom_command(
	OUTPUT ${spy_decode_dir}/SpyDecodeLog.class
	COMMAND ${CMAKE_COMMAND} -E make_directory ${spy_decode_dir}
	COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${OA_LCM_JAR} -d ${spy_decode_dir}
		${CMAKE_CURRENT_SOURCE_DIR}/SpyDecodeLog.java
	DEPENDS SpyDecodeLog.java
	COMMENT "javac SpyDecodeLog"
	VERBATIM)
add_custom_target(oa_spy_decode_log ALL DEPENDS ${spy_decode_dir}/SpyDecodeLog.class)
set(OA_SPY_DECODE_DIR ${spy_decode_dir} CACHE INTERNAL "class dir of SpyDecodeLog")

# The host terminal through a real run (needs the firmware app in the harness).
add_test(NAME telemetry_serial_pty_learning_dialogue_in_a_run
	 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serial_pty_run_test.sh $<TARGET_FILE:oa-sil>
		 ${CMAKE_CURRENT_SOURCE_DIR}/pty_board.json ${PROJECT_SOURCE_DIR}/tools/oa-term
		 ${Python3_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/pty_run)
set_tests_properties(telemetry_serial_pty_learning_dialogue_in_a_run PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 300 RUN_SERIAL TRUE)

# The same run flat out and paced at 4x real time: byte-identical logs.
add_test(NAME telemetry_log_is_identical_at_any_pacing
	 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pacing_test.sh $<TARGET_FILE:oa-sil>
		 ${CMAKE_CURRENT_SOURCE_DIR}/spy_box.json ${CMAKE_CURRENT_BINARY_DIR}/pacing 4)
set_tests_properties(telemetry_log_is_identical_at_any_pacing PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 300)

# Nothing received over LCM changes the run: a live run on a flooded udpm group logs exactly
# what a run with no network logs.
add_test(NAME telemetry_lcm_traffic_does_not_change_the_run
	 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_way_test.sh $<TARGET_FILE:oa-sil>
		 ${CMAKE_CURRENT_SOURCE_DIR}/spy_box.json $<TARGET_FILE:oa_telemetry_demo>
		 ${CMAKE_CURRENT_BINARY_DIR}/one_way)
set_tests_properties(telemetry_lcm_traffic_does_not_change_the_run PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Benchmark, not a test: cmake --build --preset release --target bench_telemetry
add_custom_target(bench_telemetry
	COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_telemetry.sh $<TARGET_FILE:oa-sil>
		${CMAKE_CURRENT_SOURCE_DIR}/replay_box.json ${CMAKE_CURRENT_BINARY_DIR}/bench
	DEPENDS oa-sil USES_TERMINAL
	COMMENT "telemetry benchmark: logging cost, log size, replay speed")

# Damaged and incomplete logs (issue 14): the strict reader, bounded decoders, verify_log; and
# oa-sil replay on damaged copies of a recorded run and on the log of a killed run: exit 2,
# "log damaged/incomplete at record N", never "identical" or a crash.
oa_add_gtest(telemetry_log_damage_test SOURCES test_log_damage.cpp LIBS sil_telemetry
	     LABELS "sil;telemetry")
add_test(NAME telemetry_replay_damaged_logs_are_rejected
	 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_damaged_logs.py
		 --oa-sil $<TARGET_FILE:oa-sil> --scenario ${CMAKE_CURRENT_SOURCE_DIR}/damage_box.json
		 --damage ${CMAKE_CURRENT_SOURCE_DIR}/damage_log.py
		 --out ${CMAKE_CURRENT_BINARY_DIR}/damaged)
set_tests_properties(telemetry_replay_damaged_logs_are_rejected PROPERTIES
		     LABELS "sil;telemetry" TIMEOUT 600)
