# Telemetry tools: tools/oa-plot, tools/oa-spy (lcm-spy under Xvfb in a private network
# namespace), tools/oa-term. Included by tools/CMakeLists.txt; the test sources live in
# tests/telemetry/.
set(oa_tel_tests ${PROJECT_SOURCE_DIR}/tests/telemetry)
set(oa_tel_env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR} OA_LCMTYPES_JAR=${OA_LCMTYPES_JAR})
set(oa_tel_decode_cp
    "OA_SPY_DECODE_CP=${OA_LCM_JAR}:/usr/share/java/jchart2d.jar:${OA_LCMTYPES_JAR}:${OA_SPY_DECODE_DIR}")

add_test(NAME tools_oa_plot_reads_logs_plots_and_exports_csv
	 COMMAND ${CMAKE_COMMAND} -E env ${oa_tel_env}
		 OA_PLOT=${CMAKE_CURRENT_SOURCE_DIR}/oa-plot
		 OA_DEMO=$<TARGET_FILE:oa_telemetry_demo>
		 ${Python3_EXECUTABLE} ${oa_tel_tests}/test_oa_plot.py)
set_tests_properties(tools_oa_plot_reads_logs_plots_and_exports_csv PROPERTIES
		     LABELS "tools;telemetry" TIMEOUT 300)

add_test(NAME tools_oa_spy_rejects_an_unknown_argument
	 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/oa-spy --no-such-option)
set_tests_properties(tools_oa_spy_rejects_an_unknown_argument PROPERTIES
		     LABELS "tools;telemetry" WILL_FAIL TRUE)

# lcm-spy itself: a udpm publisher inside unshare -n, lcm-spy on Xvfb; skipped (exit 77, with
# the reason) where unshare, Xvfb, java or root is missing.
file(STRINGS ${PROJECT_SOURCE_DIR}/sil/lcmtypes/CMakeLists.txt oa_tel_types_line
     REGEX "^set\\(types ")
string(REGEX MATCHALL "[a-z_]+_t" oa_tel_types "${oa_tel_types_line}")
list(LENGTH oa_tel_types oa_tel_ntypes)
add_test(NAME tools_oa_spy_decodes_every_channel_under_xvfb
	 COMMAND ${CMAKE_COMMAND} -E env ${oa_tel_decode_cp} ${oa_tel_tests}/spy_test.sh ${CMAKE_CURRENT_SOURCE_DIR}/oa-spy ${OA_LCMTYPES_JAR}
		 ${CMAKE_CURRENT_BINARY_DIR}/oa_spy_test ${oa_tel_ntypes} ${Python3_EXECUTABLE}
		 ${CMAKE_CURRENT_SOURCE_DIR}/oa-plot
		 -- $<TARGET_FILE:oa_telemetry_demo> --duration-s 3 --realtime 1)
set_tests_properties(tools_oa_spy_decodes_every_channel_under_xvfb PROPERTIES
		     LABELS "tools;telemetry" TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

add_test(NAME tools_oa_term_drives_the_learning_dialogue_over_a_pty
	 COMMAND ${CMAKE_COMMAND} -E env OA_TERM=${CMAKE_CURRENT_SOURCE_DIR}/oa-term
		 ${Python3_EXECUTABLE} ${oa_tel_tests}/test_oa_term.py)
set_tests_properties(tools_oa_term_drives_the_learning_dialogue_over_a_pty PROPERTIES
		     LABELS "tools;telemetry" TIMEOUT 120)

# The same with a real run: oa-sil run --lcm udpm://... --realtime 2, watched by lcm-spy.
add_test(NAME tools_oa_spy_watches_a_live_oa_sil_run_under_xvfb
	 COMMAND ${CMAKE_COMMAND} -E env "OA_SPY_CHANNELS=OA_EVENT OA_FW_IO OA_MOTOR SIM_TRUTH"
		 ${oa_tel_decode_cp}
		 ${oa_tel_tests}/spy_test.sh ${CMAKE_CURRENT_SOURCE_DIR}/oa-spy ${OA_LCMTYPES_JAR}
		 ${CMAKE_CURRENT_BINARY_DIR}/oa_spy_run_test ${oa_tel_ntypes} ${Python3_EXECUTABLE}
		 ${CMAKE_CURRENT_SOURCE_DIR}/oa-plot
		 -- $<TARGET_FILE:oa-sil> run ${oa_tel_tests}/spy_box.json
		 --out ${CMAKE_CURRENT_BINARY_DIR}/oa_spy_run_test/run --realtime 2)
set_tests_properties(tools_oa_spy_watches_a_live_oa_sil_run_under_xvfb PROPERTIES
		     LABELS "tools;telemetry" TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
