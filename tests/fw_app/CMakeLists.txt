# The supervisor, poll and terminal against fakes of the serial port and the frame store, and
# the fake 8255 of tests/fw_hctl (which decodes the HCTL-1100 bus independently of the driver).
# C only (oa_add_fw_test), so they also run on the Cortex-M4 under QEMU.
oa_add_fw_test(test_fw_poll SOURCES test_poll.c LABELS app)
oa_add_fw_test(test_fw_terminal SOURCES test_terminal.c fakes.c LABELS app)
oa_add_fw_test(test_fw_app SOURCES test_app.c fakes.c fake_board.c ${PROJECT_SOURCE_DIR}/tests/fw_hctl/fake_pia.c
	       LABELS app)
target_include_directories(test_fw_app PRIVATE ${PROJECT_SOURCE_DIR}/tests/fw_hctl)
oa_add_fw_test(test_fw_settings SOURCES test_settings.c LABELS app)
oa_add_fw_test(test_fw_app_soak SOURCES test_app_soak.c fakes.c fake_board.c
	       ${PROJECT_SOURCE_DIR}/tests/fw_hctl/fake_pia.c LABELS app)
target_include_directories(test_fw_app_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests/fw_hctl)
oa_add_fw_test(test_fw_latch SOURCES test_latch.c fakes.c fake_board.c
	       ${PROJECT_SOURCE_DIR}/tests/fw_hctl/fake_pia.c LABELS app)
target_include_directories(test_fw_latch PRIVATE ${PROJECT_SOURCE_DIR}/tests/fw_hctl)
oa_add_fw_test(test_fw_nv SOURCES test_nv.c fakes.c fake_board.c
	       ${PROJECT_SOURCE_DIR}/tests/fw_hctl/fake_pia.c LABELS app)
target_include_directories(test_fw_nv PRIVATE ${PROJECT_SOURCE_DIR}/tests/fw_hctl)
oa_add_fw_test(test_fw_detect SOURCES test_detect.c fakes.c fake_board.c
	       ${PROJECT_SOURCE_DIR}/tests/fw_hctl/fake_pia.c LABELS app)
target_include_directories(test_fw_detect PRIVATE ${PROJECT_SOURCE_DIR}/tests/fw_hctl)
