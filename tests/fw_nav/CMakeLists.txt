oa_add_fw_test(test_nav SOURCES test_nav.c)
oa_add_fw_test(test_odom SOURCES test_odom.c)
