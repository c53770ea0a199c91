# The structured-light renderer: geometry, radiometry, auto-iris, determinism, and the
# firmware's vision pipeline on rendered frames (test_render); the thesis 9.2 objects met on
# an approach at the renderer level (test_thesis92).
oa_add_gtest(test_render SOURCES test_render.cpp LIBS sil_render oa_fw LABELS render)
oa_add_gtest(test_thesis92 SOURCES test_thesis92.cpp LIBS sil_render oa_fw LABELS render)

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
add_test(NAME calibrate_learns_template_through_the_terminal
	 COMMAND oa-sil calibrate ${thesis92})
set_tests_properties(calibrate_learns_template_through_the_terminal PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "Learned Feature Parameters Are:.*learned template [0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+,[0-9]+")
add_test(NAME calibrate_rejects_unknown_material
	 COMMAND oa-sil calibrate ${thesis92} --material unobtainium)
set_tests_properties(calibrate_rejects_unknown_material PROPERTIES LABELS render
	PASS_REGULAR_EXPRESSION "--material 'unobtainium': not one of")
