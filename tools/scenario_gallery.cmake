# The scenario gallery of sil/README.md lists every file of sil/scenarios with its picture.
add_test(NAME tools_scenario_gallery_lists_every_scenario
	 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/scenario-gallery --check)
set_tests_properties(tools_scenario_gallery_lists_every_scenario PROPERTIES LABELS tools)
