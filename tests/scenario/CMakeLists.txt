# The scenario file: parser, schema validator, geometry helpers; summary.json and expectations.
oa_add_gtest(sil_scenario_test SOURCES test_scenario.cpp LIBS oa_sil_scenario LABELS scenario)
if(TARGET oa_sil_report)
	oa_add_gtest(sil_report_test SOURCES test_report.cpp LIBS oa_sil_report opencv_imgcodecs LABELS scenario)
	set_tests_properties(sil_report_test PROPERTIES ENVIRONMENT "OA_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}")
endif()

# python3-jsonschema as an independent reference for the schema and the validator.
if(TARGET oa-sil)
	file(GLOB shipped CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sil/scenarios/*.json
	     ${PROJECT_SOURCE_DIR}/tests/sil/sweep/*.json)
	set(inv ${PROJECT_SOURCE_DIR}/tests/sil/invalid)
	add_test(NAME sil_schema_agrees_with_jsonschema
		 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_schema_agrees.py
			 --oa-sil $<TARGET_FILE:oa-sil>
			 --schema ${PROJECT_SOURCE_DIR}/sil/scenario/schema.json --valid ${shipped}
			 --invalid ${inv}/unknown_key.json ${inv}/wrong_type.json
			 ${inv}/out_of_range.json ${inv}/negative_height.json
			 ${inv}/missing_required.json ${inv}/bad_enum.json ${inv}/not_an_object.json)
	set_tests_properties(sil_schema_agrees_with_jsonschema PROPERTIES LABELS scenario TIMEOUT 120)
endif()

# Input that used to crash or stall the tools (1e999, unbounded or deep input, quadratic
# parsing, a start inside an obstacle or outside the aisle): issue 14.
if(TARGET sil_world)
	oa_add_gtest(sil_scenario_limits_test SOURCES test_scenario_limits.cpp
		     LIBS oa_sil_scenario sil_world LABELS scenario)
endif()

# Generated scenario families (oa-sil generate).
if(TARGET oa_sil_generate)
	oa_add_gtest(sil_generate_test SOURCES test_generate.cpp LIBS oa_sil_generate LABELS scenario)
endif()
