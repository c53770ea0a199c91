# The firmware: three static libraries, one per layer, built the same way for the host (unit
# tests and the harness) and for the target. Boards are separate: fw/boards/<board>.
#
#   oa_fw_app      fw/app        include/app      links oa_fw_drivers, oa_fw_core
#   oa_fw_drivers  fw/drivers    include/drivers  links oa_fw_core
#   oa_fw_core     fw/core       include/core     links nothing
#   oa_fw          INTERFACE: all three, for the boards, the harness and the tests
#
# A layer sees only its own include directory and those of the layers below it, so a core
# file that includes a driver or app header, or a driver that includes an app header, does
# not compile (ctest fw_layers_*); on the target each archive is also checked to reference
# nothing above its layer.
set(OA_FW_LAYERS core drivers app)
set(oa_fw_below_core "")
set(oa_fw_below_drivers oa_fw_core)
set(oa_fw_below_app oa_fw_drivers oa_fw_core)
foreach(layer IN LISTS OA_FW_LAYERS)
	add_library(oa_fw_${layer} STATIC)
	target_include_directories(oa_fw_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include/${layer})
	target_link_libraries(oa_fw_${layer} PUBLIC ${oa_fw_below_${layer}})
	oa_fw_warnings(oa_fw_${layer})
	if(CMAKE_CROSSCOMPILING)
		target_compile_options(oa_fw_${layer} PRIVATE -ffreestanding)
	endif()
endforeach()
target_sources(oa_fw_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/err.c)
add_library(oa_fw INTERFACE)
target_link_libraries(oa_fw INTERFACE oa_fw_app oa_fw_drivers oa_fw_core)

foreach(module core/vision core/nav core/avoid core/lut drivers app)
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
		add_subdirectory(${module})
	endif()
endforeach()

if(CMAKE_CROSSCOMPILING)
	# Nothing outside a layer and the layers below it may be referenced but the compiler's own
	# memory helpers: no float (soft-float calls), no malloc, no stdio, no errno, and no call
	# up (core into a driver or the app, a driver into the app).
	foreach(layer IN LISTS OA_FW_LAYERS)
		set(libs $<TARGET_FILE:oa_fw_${layer}>)
		foreach(below IN LISTS oa_fw_below_${layer})
			string(APPEND libs "|$<TARGET_FILE:${below}>")
		endforeach()
		add_custom_command(TARGET oa_fw_${layer} POST_BUILD
			COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBS=${libs}"
				-P ${CMAKE_CURRENT_SOURCE_DIR}/../tools/cmake/check_freestanding.cmake
			COMMENT "Checking that oa_fw_${layer} references no libc, float, heap or upper-layer symbol"
			VERBATIM)
	endforeach()
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/${OA_TARGET_BOARD}/CMakeLists.txt)
		add_subdirectory(boards/${OA_TARGET_BOARD})
	endif()
else()
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/boards/sil/CMakeLists.txt)
		add_subdirectory(boards/sil)
	endif()
endif()
