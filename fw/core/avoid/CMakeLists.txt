target_sources(oa_fw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/avoid.c)
