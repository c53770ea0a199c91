# The sil board: the firmware's HAL ops over callbacks the harness supplies (no emulator here).
add_library(oa_board_sil STATIC oa_board_sil.c)
target_include_directories(oa_board_sil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oa_board_sil PUBLIC oa_fw)
oa_fw_warnings(oa_board_sil)
