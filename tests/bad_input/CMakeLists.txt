# Input that used to crash or stall oa-sil (issue 14, "Inputs that cannot crash the tools"):
# each is rejected with exit 2 and one line naming the JSON path, option or log record
# (tests/sil/check_reject.py). The parser's own cases are in tests/scenario
# (sil_scenario_limits_test), the log's in tests/telemetry (telemetry_log_damage_test,
# telemetry_replay_damaged_logs_are_rejected).
if(NOT TARGET oa-sil)
	return()
endif()
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(reject ${PROJECT_SOURCE_DIR}/tests/sil/check_reject.py)
set(ok_scenario ${PROJECT_SOURCE_DIR}/sil/scenarios/no_obstacle.json)

function(oa_bad_input name regex)
	add_test(NAME bad_input_${name}
		 COMMAND ${Python3_EXECUTABLE} ${reject} --regex=${regex} -- $<TARGET_FILE:oa-sil>
			 ${ARGN})
	set_tests_properties(bad_input_${name} PROPERTIES LABELS "sil;bad_input" TIMEOUT 60)
endfunction()

# 1e999 aborted every command that reads a scenario (rc 134)
set(huge ${here}/huge_number.json)
set(huge_re "huge_number\\.json: obstacles\\[0\\]\\.y_m: number too large for a double, got '1e999'")
oa_bad_input(run_huge_number "${huge_re}" run ${huge} --out ${out}/huge)
oa_bad_input(render_huge_number "${huge_re}" render ${huge} --out ${out}/huge.png)
oa_bad_input(calibrate_huge_number "${huge_re}" calibrate ${huge})
oa_bad_input(sweep_huge_number "${huge_re}" sweep ${huge} --out ${out}/huge_sweep)
# an endless file grew oa-sil run to 1 GB; a fifo or device is read up to the bound only
oa_bad_input(run_dev_zero "/dev/zero: larger than 4194304 bytes, the limit of a scenario file"
	     run /dev/zero --out ${out}/zero)
# --seed above 2^32 - 1 was accepted (the scenario file's seed is 0 .. 4294967295)
oa_bad_input(seed_above_32_bits "--seed: must be <= 4294967295, got '4294967296'" run
	     ${ok_scenario} --seed 4294967296 --out ${out}/seed)
oa_bad_input(seed_above_64_bits "--seed: must be <= 4294967295, got '99999999999999999999'" run
	     ${ok_scenario} --seed 99999999999999999999 --out ${out}/seed64)
# a vehicle that starts inside an obstacle, or with its body outside the aisle, is bad input
oa_bad_input(start_inside_obstacle
	     "start_inside_obstacle\\.json: obstacles\\[1\\]: the vehicle's start .* overlaps this obstacle"
	     run ${here}/start_inside_obstacle.json --out ${out}/inside)
oa_bad_input(start_outside_aisle
	     "start_outside_aisle\\.json: vehicle: the vehicle's start .* outside the aisle \\[-1\\.5, 1\\.5\\]"
	     run ${here}/start_outside_aisle.json --out ${out}/outside)
