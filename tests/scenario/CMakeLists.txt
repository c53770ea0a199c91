# The scenario file: parser, schema validator, geometry helpers; summary.json and expectations.
oa_add_gtest(sil_scenario_test SOURCES test_scenario.cpp LIBS oa_sil_scenario LABELS scenario)
if(TARGET oa_sil_report)
	oa_add_gtest(sil_report_test SOURCES test_report.cpp LIBS oa_sil_report LABELS scenario)
	set_tests_properties(sil_report_test PROPERTIES ENVIRONMENT "OA_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}")
endif()
