# The firmware: one static library, oa_fw, built the same way for the host (unit tests and the
# harness) and for the target. Each module folder adds its own sources with
# target_sources(oa_fw PRIVATE ...). Boards are separate: fw/boards/<board>.
add_library(oa_fw STATIC core/err.c)
target_include_directories(oa_fw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
oa_fw_warnings(oa_fw)
if(CMAKE_CROSSCOMPILING)
	target_compile_options(oa_fw PRIVATE -ffreestanding)
endif()

foreach(module core/vision core/nav core/avoid core/lut drivers app)
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
		add_subdirectory(${module})
	endif()
endforeach()

if(CMAKE_CROSSCOMPILING)
	# Nothing outside the library itself may be referenced but the compiler's own memory
	# helpers: no float (soft-float calls), no malloc, no stdio, no errno.
	add_custom_command(TARGET oa_fw POST_BUILD
		COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:oa_fw>
			-P ${PROJECT_SOURCE_DIR}/tools/cmake/check_freestanding.cmake
		COMMENT "Checking that the firmware references no libc, float or heap symbol")
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/${OA_TARGET_BOARD}/CMakeLists.txt)
		add_subdirectory(boards/${OA_TARGET_BOARD})
	endif()
else()
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/sil/CMakeLists.txt)
		add_subdirectory(boards/sil)
	endif()
endif()
