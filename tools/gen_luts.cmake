# The generated tables of fw/core/lut: regenerated and compared with the committed files, and
# every entry recomputed in double precision from its definition.
add_test(NAME tools_gen_luts_up_to_date
	 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_luts.py
		 --compare ${PROJECT_SOURCE_DIR}/fw/core/lut)
add_test(NAME tools_gen_luts_match_double_precision
	 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_luts.py
		 --verify ${PROJECT_SOURCE_DIR}/fw/core/lut)
# The verifier must be able to fail: one spoiled entry per table is caught.
add_test(NAME tools_gen_luts_verifier_catches_a_wrong_entry
	 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_luts.py --self-test)
set_tests_properties(tools_gen_luts_up_to_date tools_gen_luts_match_double_precision
		     tools_gen_luts_verifier_catches_a_wrong_entry PROPERTIES LABELS tools)
