target_sources(oa_fw_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nav.c ${CMAKE_CURRENT_SOURCE_DIR}/odom.c)
