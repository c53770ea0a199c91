# Vision pipeline: letterbox, low-pass, turning points, features, code map, calibration.
# Pure computation on caller buffers; the frame-store reads are fw/drivers/framestore.c.
target_sources(oa_fw_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/vision.c)
