oa_add_fw_test(test_avoid SOURCES test_avoid.c)
