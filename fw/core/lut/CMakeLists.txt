# Generated tables (tools/gen_luts.py); the ctests in tools/gen_luts.cmake keep them current.
# lookup.c is the one hand-written file here: the table look-up, oa_lut_recovery_steps().
target_sources(oa_fw_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sin.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/recovery_thesis.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/recovery_hyperbola.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/lookup.c)
