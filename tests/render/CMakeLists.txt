# The structured-light renderer: geometry, radiometry, auto-iris, determinism, and the
# firmware's vision pipeline on rendered frames (test_render); the thesis 9.2 objects met on
# an approach at the renderer level (test_thesis92).
oa_add_gtest(test_render SOURCES test_render.cpp LIBS sil_render sil_render_scenario oa_fw LABELS render)
oa_add_gtest(test_thesis92 SOURCES test_thesis92.cpp LIBS sil_render sil_render_scenario oa_fw LABELS render)

# The commands, end to end (the oa-sil target is built by sil/app).
set(thesis92 ${PROJECT_SOURCE_DIR}/sil/scenarios/thesis92_card.json)
add_test(NAME render_report_bare_floor_shows_no_code
	 COMMAND oa-sil render --report)
set_tests_properties(render_report_bare_floor_shows_no_code PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "bare floor shows the code in the letterbox: no")
add_test(NAME render_writes_frame_and_letterbox_plot
	 COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
		 $<TARGET_FILE:oa-sil> render ${thesis92} --t 11.5 --out card.png --pgm card.pgm)
set_tests_properties(render_writes_frame_and_letterbox_plot PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "card.png and card_letterbox.png")
add_test(NAME render_rejects_negative_time
	 COMMAND oa-sil render ${thesis92} --t -1 --out x.png)
set_tests_properties(render_rejects_negative_time PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "oa-sil: --t -1: must be >= 0 seconds")
# The card's scenario is in the thesis optics set: the board stands inside its band (0.68 ..
# 0.89 m; the default 1.0 m is too far there).
add_test(NAME calibrate_learns_template_through_the_terminal
	 COMMAND oa-sil calibrate ${thesis92} --distance 0.8)
set_tests_properties(calibrate_learns_template_through_the_terminal PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "Learned Feature Parameters Are:.*learned template [0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+")
add_test(NAME calibrate_rejects_unknown_material
	 COMMAND oa-sil calibrate ${thesis92} --material unobtainium)
set_tests_properties(calibrate_rejects_unknown_material PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "--material 'unobtainium': not one of")

# Benchmark, not a test: render cost per frame (sil/README.md).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE sil_render)
oa_host_warnings(bench_render)

# Closed loop (label sil): the harness scenarios with the rendered camera, held to the same
# expectations as tests/sil/CMakeLists.txt holds the geometric camera to, and the thesis 9.2
# scenarios (sil/scenarios/thesis92_*.json). Minutes each in the dev (ASan) build.
set(check_run ${PROJECT_SOURCE_DIR}/tests/sil/check_run.py)
set(scen ${PROJECT_SOURCE_DIR}/sil/scenarios)
set(rout ${CMAKE_CURRENT_BINARY_DIR}/out)
function(oa_render_rendered_test name)
	add_test(NAME sil_rendered_${name}
		 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_rendered.py
			 --check ${check_run} --oa-sil $<TARGET_FILE:oa-sil>
			 --scenario ${scen}/${name}.json --out ${rout}/rendered_${name} ${ARGN})
	set_tests_properties(sil_rendered_${name} PROPERTIES LABELS "sil;render" TIMEOUT 1500)
endfunction()
function(oa_render_thesis_test name)
	add_test(NAME sil_${name}
		 COMMAND ${Python3_EXECUTABLE} ${check_run} --oa-sil $<TARGET_FILE:oa-sil>
			 --scenario ${scen}/${name}.json --out ${rout}/${name} ${ARGN})
	set_tests_properties(sil_${name} PROPERTIES LABELS "sil;render" TIMEOUT 1500)
endfunction()
if(EXISTS ${check_run})
	oa_render_rendered_test(no_obstacle --outcome no_obstacle --detected false --collision false
				--max-abs-dev 0.02 --max-false 0)
	oa_render_rendered_test(single_box_centre --outcome rejoined --collision false
				--host-reacquired true --max-final-dev 0.02)
	oa_render_rendered_test(from_left --outcome rejoined --collision false --side right)
	oa_render_rendered_test(from_right --outcome rejoined --collision false --side left)
	# narrow_gap's aisle (+/- 0.8 m) leaves no way round the pair: the unit halts
	oa_render_rendered_test(narrow_gap --outcome halted_cannot_pass --collision false)
	oa_render_rendered_test(wall_across --outcome halted_cannot_pass --collision false)
	oa_render_rendered_test(default --outcome rejoined --collision false --host-reacquired true)

	oa_render_thesis_test(thesis92_matt_black --detected true)
	oa_render_thesis_test(thesis92_gloss_white --detected true)
	oa_render_thesis_test(thesis92_floor_marking --outcome no_obstacle --detected false
			      --collision false --max-false 0)
	# With the learned template the bars wall leaves the vehicle on its wire (a rare single
	# positive scan, 0-1.3 % of frames depending on the heading, is rejected by the poll).
	oa_render_thesis_test(thesis92_bars_wall --collision false --max-abs-dev 0.02)
	# The 50 x 20 mm card, in the thesis optics set (sil/README.md, "Optics sets"): detected
	# (never under the harness optics, where one code period is 62-68 mm on it).
	oa_render_thesis_test(thesis92_card --detected true --collision false)
	# Expected failure, recorded (sil/README.md, "Structured-light renderer"): uniform bars
	# pass the default template in about 35 % of frames and the vehicle avoids a wall.
	oa_render_thesis_test(thesis92_bars_wall_defaults --collision false --max-abs-dev 0.02)
	set_tests_properties(sil_thesis92_bars_wall_defaults PROPERTIES WILL_FAIL TRUE)
endif()

# overrides.optics / overrides.render: applied by name, checked with the key's path.
set(rs ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
add_test(NAME render_report_thesis_optics_set
	 COMMAND oa-sil render --report --optics thesis)
set_tests_properties(render_report_thesis_optics_set PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "floor lit  from 0.70 to 0.90 m.*bare floor shows the code in the letterbox: no.*code period 16.0 px = 51.8 mm, the 8 letterbox rows span 20.4 mm")
add_test(NAME render_rejects_unknown_optics_set
	 COMMAND oa-sil render --report --optics pinhole)
set_tests_properties(render_rejects_unknown_optics_set PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "--optics pinhole: unknown optics set \\(one of harness thesis\\)")
add_test(NAME render_report_uses_scenario_optics
	 COMMAND oa-sil render ${rs}/pitch14.json --report)
set_tests_properties(render_report_uses_scenario_optics PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "pitch \\+14.0 deg.*bare floor shows the code in the letterbox: YES")
add_test(NAME render_rejects_unknown_optics_field
	 COMMAND oa-sil render ${rs}/bad_optics.json --report)
set_tests_properties(render_rejects_unknown_optics_field PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "^oa-sil: .*bad_optics.json: overrides.optics.camera_pitch: unknown field")
add_test(NAME calibrate_rejects_non_integer_render_field
	 COMMAND oa-sil calibrate ${rs}/bad_render.json)
set_tests_properties(calibrate_rejects_non_integer_render_field PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "overrides.render.supersample: must be an integer, got 2.5")

# oa-sil run applies the same overrides: an unknown optics field stops the run before it starts
# (it used to be ignored by the simulation, which built its camera from the defaults).
add_test(NAME run_rejects_unknown_optics_field
	 COMMAND oa-sil run ${rs}/bad_optics.json --out ${CMAKE_CURRENT_BINARY_DIR}/bad_optics_run)
set_tests_properties(run_rejects_unknown_optics_field PROPERTIES LABELS "render;sil"
	PASS_REGULAR_EXPRESSION "^oa-sil: .*bad_optics.json: overrides.optics.camera_pitch: unknown field")
# overrides.render is checked on the geometric camera too, which does not render (it used to be
# ignored there unchecked).
add_test(NAME run_rejects_bad_render_field_on_geometric_camera
	 COMMAND oa-sil run ${rs}/bad_render_geometric.json
		 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_render_geometric_run)
set_tests_properties(run_rejects_bad_render_field_on_geometric_camera PROPERTIES LABELS "render;sil"
	PASS_REGULAR_EXPRESSION "^oa-sil: .*bad_render_geometric.json: overrides.render.supersample: must be an integer, got 2.5")
