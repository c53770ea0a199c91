# HCTL-1100 driver and PIA abstraction against a fake PIA: bus sequences and byte orders.
# C only (oa_add_fw_test), so the same tests also run on the Cortex-M4 under QEMU.
oa_add_fw_test(test_fw_hctl_bus SOURCES test_hctl_bus.c fake_pia.c LABELS hctl)
oa_add_fw_test(test_fw_pia SOURCES test_pia.c fake_pia.c LABELS hctl)
