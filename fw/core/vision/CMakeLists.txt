# Vision pipeline: letterbox, low-pass, turning points, features, code map, calibration.
target_sources(oa_fw PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/vision.c)
