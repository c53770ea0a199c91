# The lock-step simulation loop: world, motor board, host, camera and the firmware on the sil
# board, on one simulated clock.
set(sil_sim_fw_glue firmware_none.cpp)
if(EXISTS ${PROJECT_SOURCE_DIR}/fw/include/oa/app.h AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware.cpp)
	set(sil_sim_fw_glue firmware.cpp)
endif()
add_library(sil_sim STATIC sim.cpp ${sil_sim_fw_glue})
target_link_libraries(sil_sim PUBLIC sil_world sil_camera sil_host sil_hw sil_render
		      oa_sil_scenario oa_board_sil oa_fw)
target_include_directories(sil_sim PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(sil_sim)
