target_sources(oa_fw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nav.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/recovery_lookup.c)
