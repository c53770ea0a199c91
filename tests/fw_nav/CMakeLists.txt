oa_add_fw_test(test_nav SOURCES test_nav.c)
