# Motor-board emulators (sil/hw) alone, and the firmware's HCTL-1100 driver closed through them.
oa_add_gtest(test_hw_emulators SOURCES test_pia8255.cpp test_hctl1100.cpp test_motor_board.cpp
	     test_bus_fast_path.cpp test_motor_fast_path.cpp
	     LIBS sil_hw LABELS hw)
oa_add_gtest(test_hw_closed_loop SOURCES test_closed_loop.cpp LIBS sil_hw oa_fw LABELS hw)
