oa_add_fw_test(test_avoid SOURCES test_avoid.c)
oa_add_fw_test(test_avoid_safe SOURCES test_avoid_safe.c)

# Differential test against an independent Python transcription of the listing (host only).
if(NOT CMAKE_CROSSCOMPILING)
	add_executable(avoid_trace avoid_trace.c)
	target_link_libraries(avoid_trace PRIVATE oa_fw)
	add_test(NAME avoid_matches_independent_model
		 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/avoid_model.py
			 --exe $<TARGET_FILE:avoid_trace>)
	set_tests_properties(avoid_matches_independent_model PROPERTIES LABELS "unit;avoid")
endif()
oa_add_fw_test(test_approach SOURCES test_approach.c LABELS avoid)
