# The harness as a user meets it (label harness; issue 17): oa-sil's version, help and option
# types; sweep reports (known failures, totals, results.csv, index.html in headless Chromium,
# --seeds, --set) and their robustness (names, atomic writes, Ctrl-C); Ctrl-C on a paced run;
# and every command block of README.md's "Using the harness" in a fresh copy of the
# repository with the harness installed into it (label readme).
if(NOT TARGET oa-sil)
	return()
endif()
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

add_test(NAME harness_version_help_and_option_types
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_cli.py --oa-sil $<TARGET_FILE:oa-sil>
		 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(harness_version_help_and_option_types PROPERTIES LABELS harness TIMEOUT 300)

add_test(NAME harness_sweep_report_known_failures_seeds_names_interrupt
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_sweep_report.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenarios ${here}/scenarios --out ${out}/sweep)
set_tests_properties(harness_sweep_report_known_failures_seeds_names_interrupt PROPERTIES
		     LABELS harness TIMEOUT 600 FIXTURES_SETUP harness_sweep_out)

add_test(NAME harness_sweep_index_html_in_headless_chromium
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_index_chromium.py
		 --index ${out}/sweep/mixed/index.html --out ${out}/chromium)
set_tests_properties(harness_sweep_index_html_in_headless_chromium PROPERTIES
		     LABELS harness TIMEOUT 300 FIXTURES_REQUIRED harness_sweep_out
		     SKIP_RETURN_CODE 77)

add_test(NAME harness_run_ctrl_c_writes_interrupted_summary_and_closes_log
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_run_interrupt.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${PROJECT_SOURCE_DIR}/sil/scenarios/default.json --out ${out}/interrupt)
set_tests_properties(harness_run_ctrl_c_writes_interrupted_summary_and_closes_log PROPERTIES
		     LABELS harness TIMEOUT 300)

# Every ```sh block of README.md's "Using the harness", in a copy of the repository with the
# harness installed from this build (cmake --install: oa-sil, the tools, the LCM types).
add_test(NAME readme_using_the_harness_blocks_in_a_fresh_copy
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_readme.py --source ${PROJECT_SOURCE_DIR}
		 --build ${CMAKE_BINARY_DIR} --out ${out}/readme)
set_tests_properties(readme_using_the_harness_blocks_in_a_fresh_copy PROPERTIES
		     LABELS "readme;harness" TIMEOUT 900)

add_test(NAME harness_check_params_and_schema_key
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_check_params.py --oa-sil $<TARGET_FILE:oa-sil>
		 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(harness_check_params_and_schema_key PROPERTIES LABELS harness TIMEOUT 300)

add_test(NAME harness_render_at_t_shows_the_run_frame
	 COMMAND ${CMAKE_COMMAND} -E env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR}
		 ${Python3_EXECUTABLE} ${here}/test_render_at_t.py --oa-sil $<TARGET_FILE:oa-sil>
		 --oa-plot ${PROJECT_SOURCE_DIR}/tools/oa-plot
		 --scenario ${PROJECT_SOURCE_DIR}/sil/scenarios/default.json --out ${out}/render_at_t)
set_tests_properties(harness_render_at_t_shows_the_run_frame PROPERTIES LABELS harness
		     TIMEOUT 600)

add_test(NAME harness_log_bounds_and_oa_plot_obstacles_frames
	 COMMAND ${CMAKE_COMMAND} -E env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR}
		 ${Python3_EXECUTABLE} ${here}/test_oa_plot_scenario.py --oa-sil $<TARGET_FILE:oa-sil>
		 --oa-plot ${PROJECT_SOURCE_DIR}/tools/oa-plot --scenario ${here}/scenarios/quick_box.json
		 --out ${out}/oa_plot)
set_tests_properties(harness_log_bounds_and_oa_plot_obstacles_frames PROPERTIES LABELS harness
		     TIMEOUT 600)

# oa-sil run --view under Xvfb (screenshots checked by colour), --video and --gif read back
# by readers of their own (issue 17). The viewer process under ASan: Qt and FFmpeg leak at
# exit, which is not the harness's (leak checking off for these two).
add_test(NAME harness_run_view_under_xvfb_screenshot
	 COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
		 ${Python3_EXECUTABLE} ${here}/test_view.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${here}/scenarios/quick_box.json --out ${out}/view)
set_tests_properties(harness_run_view_under_xvfb_screenshot PROPERTIES LABELS harness
		     TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME harness_run_video_and_gif_frames
	 COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
		 ${Python3_EXECUTABLE} ${here}/test_video_gif.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${here}/scenarios/quick_box.json --out ${out}/video)
set_tests_properties(harness_run_video_and_gif_frames PROPERTIES LABELS harness TIMEOUT 300
		     SKIP_RETURN_CODE 77)

# oa-plot on damaged logs: "the log has gaps at ...", holes left empty (issue 17).
add_test(NAME harness_oa_plot_reports_log_gaps
	 COMMAND ${CMAKE_COMMAND} -E env OA_LCMTYPES_PYDIR=${OA_LCMTYPES_PYDIR}
		 ${Python3_EXECUTABLE} ${here}/test_oa_plot_gaps.py --oa-sil $<TARGET_FILE:oa-sil>
		 --oa-plot ${PROJECT_SOURCE_DIR}/tools/oa-plot --scenario ${here}/scenarios/quick_box.json
		 --out ${out}/oa_plot_gaps)
set_tests_properties(harness_oa_plot_reports_log_gaps PROPERTIES LABELS harness TIMEOUT 600)

# oa-sil calibrate names why it rejects a board, each reason (issue 17).
add_test(NAME harness_calibrate_names_each_rejection_reason
	 COMMAND ${Python3_EXECUTABLE} ${here}/test_calibrate_reasons.py --oa-sil $<TARGET_FILE:oa-sil>
		 --default ${PROJECT_SOURCE_DIR}/sil/scenarios/default.json --scenarios ${here}/scenarios)
set_tests_properties(harness_calibrate_names_each_rejection_reason PROPERTIES LABELS harness
		     TIMEOUT 300)
