# The supervisor (app.c), its configuration and by-name field registry (app_cfg.c), the motion
# primitives TURN and ADVANCE (motion.c), the majority poll, the terminal and the settings.
target_sources(oa_fw_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/app_cfg.c ${CMAKE_CURRENT_SOURCE_DIR}/motion.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/poll.c ${CMAKE_CURRENT_SOURCE_DIR}/settings.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/terminal.c ${CMAKE_CURRENT_SOURCE_DIR}/nvstore.c
	       ${CMAKE_CURRENT_SOURCE_DIR}/detect.c)
