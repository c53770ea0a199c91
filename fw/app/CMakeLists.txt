target_sources(oa_fw_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app.c ${CMAKE_CURRENT_SOURCE_DIR}/poll.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/settings.c ${CMAKE_CURRENT_SOURCE_DIR}/terminal.c)
