target_sources(oa_fw_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/avoid.c ${CMAKE_CURRENT_SOURCE_DIR}/approach.c)
