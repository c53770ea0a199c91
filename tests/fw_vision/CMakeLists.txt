# Firmware vision pipeline: C unit tests on the tiny runner (host and Cortex-M4 under QEMU).
# Every expectation is computed by hand in the test (see the comments), never by the code.
oa_add_fw_test(test_vision_stages SOURCES test_vision_stages.c LABELS vision)
oa_add_fw_test(test_vision_codes SOURCES test_vision_codes.c LABELS vision)
oa_add_fw_test(test_vision_learn SOURCES test_vision_learn.c LABELS vision)
oa_add_fw_test(test_vision_scan SOURCES test_vision_scan.c LABELS vision)
