# Generated tables (tools/gen_luts.py); the ctests in tools/gen_luts.cmake keep them current.
target_sources(oa_fw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sin.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/recovery_thesis.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/recovery_hyperbola.c)
