# The lock-step simulation loop: world, motor board, host, camera and the firmware on the sil
# board, on one simulated clock.
add_library(sil_sim STATIC sim.cpp referee.cpp firmware.cpp rig.cpp fw_config.cpp overrides.cpp faults.cpp timing.cpp)
target_link_libraries(sil_sim PUBLIC sil_world sil_camera sil_host sil_hw sil_render sil_render_scenario
		      oa_sil_scenario oa_board_sil oa_fw)
target_include_directories(sil_sim PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(sil_sim)

# Benchmark (not a test): realtime factor of a scenario (default: sil/scenarios/default.json).
add_executable(sil_realtime_bench bench/realtime.cpp)
target_link_libraries(sil_realtime_bench PRIVATE sil_sim)
target_compile_definitions(sil_realtime_bench
			   PRIVATE OA_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/sil/scenarios/default.json")
oa_host_warnings(sil_realtime_bench)
