oa_add_fw_test(test_err SOURCES test_err.c)
