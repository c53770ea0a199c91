# Emulators of the motor board: 8255 PIA, HCTL-1100, HOST/8031 mux, DC motor drives.
# Written from the shared HCTL-1100/8255 reference; no firmware code inside.
add_library(sil_hw STATIC pia8255.cpp hctl1100.cpp motor.cpp motor_board.cpp)
target_link_libraries(sil_hw PUBLIC sil_common)
oa_sil_library(sil_hw)

# Benchmark (not a test): the step response and move durations of the listing's tuning.
add_executable(hw_step_response bench/step_response.cpp)
target_link_libraries(hw_step_response PRIVATE sil_hw oa_fw)
oa_host_warnings(hw_step_response)
add_test(NAME bench_hw_step_response_runs COMMAND hw_step_response)
set_tests_properties(bench_hw_step_response_runs PROPERTIES LABELS bench TIMEOUT 300
		     PASS_REGULAR_EXPRESSION "TURN \\(\\+290h/-290h\\) *: finished")
