# Board mps2-an386 (Arm MPS2 FPGA image AN386: Cortex-M4, run under QEMU).
#   oa_board_mps2_an386_test_startup  vector table + rdimon reset: linked into every target test
#   oa_fw_mps2_an386                  the firmware image: startup, board HAL, main, oa_fw
# The tests/target folder links the unit tests with the first; see README.md here.
set(OA_BOARD_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_library(oa_board_mps2_an386_test_startup OBJECT
	    startup/vectors.c startup/reset_rdimon.c startup/semihost.c)
target_include_directories(oa_board_mps2_an386_test_startup PUBLIC ${OA_BOARD_DIR}/startup)
oa_fw_warnings(oa_board_mps2_an386_test_startup)

# What tests/target passes to oa_add_fw_test (OA_TARGET_TEST_LIBS, OA_TARGET_TEST_LINK_OPTIONS).
set_property(GLOBAL PROPERTY OA_BOARD_TEST_LIBS oa_board_mps2_an386_test_startup)
set_property(GLOBAL PROPERTY OA_BOARD_TEST_LINK_OPTIONS
	     -L${OA_BOARD_DIR}/ld -T${OA_BOARD_DIR}/ld/mps2_an386_test.ld)
set_property(GLOBAL PROPERTY OA_BOARD_DIR ${OA_BOARD_DIR})

get_filename_component(oa_cross_bin ${CMAKE_NM} DIRECTORY)
find_program(OA_SIZE NAMES arm-none-eabi-size HINTS ${oa_cross_bin} REQUIRED)

# The firmware's own size, with no board or test code: one line per module object.
add_custom_target(oa_fw_size ALL
	COMMAND ${CMAKE_COMMAND} -E echo "oa_fw objects (arm-none-eabi-size -t), core, drivers, app:"
	COMMAND ${OA_SIZE} -t $<TARGET_FILE:oa_fw_core> $<TARGET_FILE:oa_fw_drivers>
		$<TARGET_FILE:oa_fw_app>
	DEPENDS oa_fw_core oa_fw_drivers oa_fw_app VERBATIM)

if(EXISTS ${PROJECT_SOURCE_DIR}/fw/include/app/oa/app.h)
	add_executable(oa_fw_mps2_an386 main.c board.c startup/vectors.c startup/reset_bare.c
		       startup/semihost.c)
	target_include_directories(oa_fw_mps2_an386 PRIVATE ${OA_BOARD_DIR} ${OA_BOARD_DIR}/startup)
	target_link_libraries(oa_fw_mps2_an386 PRIVATE oa_fw)
	target_compile_options(oa_fw_mps2_an386 PRIVATE -ffreestanding)
	target_link_options(oa_fw_mps2_an386 PRIVATE -nostartfiles -L${OA_BOARD_DIR}/ld
			    -T${OA_BOARD_DIR}/ld/mps2_an386_fw.ld
			    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/oa_fw_mps2_an386.map)
	set_target_properties(oa_fw_mps2_an386 PROPERTIES SUFFIX .elf
			      LINK_DEPENDS "${OA_BOARD_DIR}/ld/mps2_an386_fw.ld;${OA_BOARD_DIR}/ld/sections.ld")
	oa_fw_warnings(oa_fw_mps2_an386)
	# The budget line the README records: flash = text + data, RAM = data + bss (+ stack).
	add_custom_command(TARGET oa_fw_mps2_an386 POST_BUILD
		COMMAND ${CMAKE_COMMAND} -E echo "firmware image (budget: flash 16384, RAM 4096 incl. 1024 stack):"
		COMMAND ${OA_SIZE} $<TARGET_FILE:oa_fw_mps2_an386>
		VERBATIM)
endif()
