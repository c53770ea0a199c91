# SIL scenarios through oa-sil (label sil): each test scenario of sil/scenarios/ run headless
# and its summary.json checked here against the issue's expectations (check_run.py, not the
# scenario's own expect block); determinism at any pacing; bad input rejected with exit 2 and a
# message naming the key; oa-sil sweep. Scenario runs take minutes in the dev (ASan) build.
if(NOT TARGET oa-sil)
	return()
endif()
set(sil_dir ${PROJECT_SOURCE_DIR}/sil/scenarios)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

function(oa_sil_scenario_test name)
	add_test(NAME sil_${name}
		 COMMAND ${Python3_EXECUTABLE} ${here}/check_run.py --oa-sil $<TARGET_FILE:oa-sil>
			 --scenario ${sil_dir}/${name}.json --out ${out}/${name} ${ARGN})
	set_tests_properties(sil_${name} PROPERTIES LABELS sil TIMEOUT 1500)
endfunction()

oa_sil_scenario_test(no_obstacle --outcome no_obstacle --detected false --collision false
		     --max-abs-dev 0.02 --max-false 0)
oa_sil_scenario_test(single_box_centre --outcome rejoined --collision false
		     --host-reacquired true --max-final-dev 0.02)
oa_sil_scenario_test(from_left --outcome rejoined --collision false --side right)
oa_sil_scenario_test(from_right --outcome rejoined --collision false --side left)
oa_sil_scenario_test(narrow_gap --outcome halted_cannot_pass --collision false)
oa_sil_scenario_test(wall_across --outcome halted_cannot_pass --collision false)
oa_sil_scenario_test(default --outcome rejoined --collision false --host-reacquired true)

# Issue 13's referee gap: a hand-back on the wire after a false detection, before the wall that
# blocks the aisle, is not a pass (the run goes on while a wall lies across the body's band ahead).
add_test(NAME sil_blocked_false_detection_is_not_a_pass
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_run.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${here}/regress/blocked_false_detection.json
		 --out ${out}/blocked_false_detection --outcome halted_cannot_pass --collision false
		 "--event=drives_taken=no obstacle in the light" --event=cannot_pass=aisle_limit)
set_tests_properties(sil_blocked_false_detection_is_not_a_pass PROPERTIES LABELS sil
		     TIMEOUT 1500)

# Thesis 9.4 (a wall 0.4 m from the vehicle's side, the obstacle on the path): the seeds whose
# runs timed out before the wire fix of RECOVER (issue 13: dead reckoning 0.11-0.16 m off after
# the detour carried the return across the wire towards the wall) rejoin within 5 mm.
foreach(seed 7 16 18)
	add_test(NAME sil_thesis94_wall_seed_${seed}_rejoins
		 COMMAND ${Python3_EXECUTABLE} ${here}/check_run.py --oa-sil $<TARGET_FILE:oa-sil>
			 --scenario ${sil_dir}/thesis/thesis94_accuracy.json --seed ${seed}
			 --out ${out}/thesis94_seed_${seed} --outcome rejoined --collision false
			 --host-reacquired true --max-final-dev 0.005)
	set_tests_properties(sil_thesis94_wall_seed_${seed}_rejoins PROPERTIES LABELS sil
			     TIMEOUT 1500)
endforeach()

add_test(NAME sil_determinism_any_pacing
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_determinism.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${sil_dir}/default.json --out ${out}/determinism)
set_tests_properties(sil_determinism_any_pacing PROPERTIES LABELS sil TIMEOUT 3000)

add_test(NAME sil_sweep_parallel_results_and_exit_codes
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_sweep.py --oa-sil $<TARGET_FILE:oa-sil>
		 --dir ${here}/sweep --out ${out}/sweep)
set_tests_properties(sil_sweep_parallel_results_and_exit_codes PROPERTIES LABELS sil TIMEOUT 600)

# Bad input: exit 2, one line naming the key (or the option), nothing written.
function(oa_sil_reject name regex)
	add_test(NAME sil_rejects_${name}
		 COMMAND ${Python3_EXECUTABLE} ${here}/check_reject.py --regex=${regex} --
			 $<TARGET_FILE:oa-sil> ${ARGN})
	set_tests_properties(sil_rejects_${name} PROPERTIES LABELS sil TIMEOUT 120)
endfunction()
function(oa_sil_reject_file name regex)
	oa_sil_reject(${name} "^oa-sil: .*invalid/${name}\\.json: ${regex}" run
		      ${here}/invalid/${name}.json --out ${out}/invalid/${name})
endfunction()
oa_sil_reject_file(unknown_key "unknown key 'colour' at obstacles\\[0\\]")
oa_sil_reject_file(wrong_type "obstacles\\[0\\]\\.height_m: must be a number, got a string 'tall'")
oa_sil_reject_file(out_of_range "host\\.speed_m_s: must be <= 2, got 3")
oa_sil_reject_file(negative_height "obstacles\\[1\\]\\.height_m: must be > 0, got -0\\.2")
oa_sil_reject_file(missing_required "walls\\[0\\]: missing required key 'to_m'")
oa_sil_reject_file(bad_enum "camera: must be one of rendered, geometric, got 'fisheye'")
oa_sil_reject_file(malformed "malformed JSON: .*line 5, column 10")
oa_sil_reject_file(unsupported_fault "faults\\[0\\]\\.kind: must be one of camera_off, .*, got 'camera_freeze'")
oa_sil_reject_file(fault_unknown_param "unknown key 'gain' at faults\\[1\\] \\(allowed: kind, t_s, duration_s, after_phase, factor\\)")
oa_sil_reject_file(fault_bad_wheel "faults\\[0\\]\\.wheel: must be one of left, right, got 'middle'")
oa_sil_reject_file(fault_no_duration "faults\\[2\\]\\.duration_s: must be > 0 for a camera_off fault, got 0")
oa_sil_reject_file(fault_bad_range "faults\\[0\\]\\.xor_mask: must be <= 255, got 256")
oa_sil_reject_file(fault_no_kind "faults\\[0\\]: missing required key 'kind'")
oa_sil_reject_file(fault_bad_phase "faults\\[0\\]\\.after_phase: must be one of turn, margin, advance, recover, got 'returning'")
oa_sil_reject_file(duplicate_key "duplicate key 'speed_m_s' at host")
oa_sil_reject_file(motion_backwards "obstacles\\[0\\]\\.motion\\[1\\]\\.t_s: must be greater")
oa_sil_reject_file(not_an_object "must be an object, got an array")
oa_sil_reject_file(unknown_fw_override "overrides\\.fw\\.no_such_field")
oa_sil_reject_file(unknown_vehicle_override "overrides\\.vehicle\\.warp_drive")
oa_sil_reject(missing_file "no/such/scenario\\.json: cannot open" run no/such/scenario.json)
oa_sil_reject(bad_seed "--seed: must be a non-negative integer, got '-1'" run
	      ${sil_dir}/no_obstacle.json --seed=-1 --out ${out}/invalid/bad_seed)
oa_sil_reject(bad_realtime "--realtime: .*0" run ${sil_dir}/no_obstacle.json --realtime 0
	      --out ${out}/invalid/bad_realtime)
oa_sil_reject(bad_out "--out .*: cannot create the directory" run ${sil_dir}/no_obstacle.json
	      --out ${here}/sweep/quick_passes.json/x)
oa_sil_reject(bad_log "--log: cannot write log file" run ${sil_dir}/no_obstacle.json
	      --log ${here}/sweep/quick_passes.json/x.lcmlog --out ${out}/invalid/bad_log)
oa_sil_reject(bad_serial "--serial: expected T_S:TEXT" run ${sil_dir}/no_obstacle.json
	      --serial nocolon --out ${out}/invalid/bad_serial)
oa_sil_reject(sweep_bad_file_before_any_run "invalid/bad_enum\\.json: camera" sweep
	      ${here}/sweep ${here}/invalid/bad_enum.json --out ${out}/invalid/sweep_bad)
# Every override group is checked by the same field tables when a scenario is loaded, whatever
# its camera and whatever the command: sweep --set (before any run starts; the geometric camera
# does not render, yet overrides.render is checked) and render (which uses neither the vehicle
# nor the firmware, yet rejects a bad overrides.vehicle / overrides.fw).
oa_sil_reject(sweep_set_checked_by_the_field_table
	      "quick_passes\\.json: overrides\\.render\\.nosuch: unknown field \\(one of ambient .*\\) \\(after --set\\)"
	      sweep ${here}/sweep/quick_passes.json --set overrides.render.nosuch=1
	      --out ${out}/invalid/sweep_set_render)
oa_sil_reject(sweep_set_range_checked_by_the_field_table
	      "quick_passes\\.json: overrides\\.vehicle\\.mass_kg: must be in \\[5, 2000\\] \\(mass of the vehicle, kg\\), got 1 \\(after --set\\)"
	      sweep ${here}/sweep/quick_passes.json --set overrides.vehicle.mass_kg=1
	      --out ${out}/invalid/sweep_set_vehicle)
oa_sil_reject(render_checks_vehicle_overrides
	      "invalid/unknown_vehicle_override\\.json: overrides\\.vehicle\\.warp_drive: unknown field \\(one of mass_kg"
	      render ${here}/invalid/unknown_vehicle_override.json --report)
oa_sil_reject(render_checks_fw_overrides
	      "invalid/unknown_fw_override\\.json: overrides\\.fw\\.no_such_field: unknown field \\(one of enough_advances"
	      render ${here}/invalid/unknown_fw_override.json --report)
oa_sil_reject(sweep_missing_path "no/such/dir: no such scenario file or directory" sweep
	      no/such/dir --out ${out}/invalid/sweep_missing)
oa_sil_reject(sweep_bad_jobs "--jobs: .*0" sweep ${here}/sweep --jobs 0 --out ${out}/invalid/jobs)

# Benchmark, not a test: `ninja bench_sil_realtime` prints the realtime factor of default.json
# (build type matters: use the release preset for the figures in sil/README.md).
add_custom_target(bench_sil_realtime
	COMMAND ${Python3_EXECUTABLE} ${here}/bench_realtime.py --oa-sil $<TARGET_FILE:oa-sil>
	DEPENDS oa-sil USES_TERMINAL)

# The world's noise model: with "world": {"noise": "realistic"} the seed matters, and repeats.
add_test(NAME sil_noise_seed_matters_and_repeats
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_noise.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${sil_dir}/default.json --out ${out}/noise)
set_tests_properties(sil_noise_seed_matters_and_repeats PROPERTIES LABELS sil TIMEOUT 1500)
oa_sil_reject(generate_bad_family "FAMILY: unknown family 'flying_saucer'" generate flying_saucer
	      --n 3 --out ${out}/invalid/generate_bad_family)
oa_sil_reject(generate_bad_n "--n: must be in 1\\.\\.100000, got 0" generate thin --n 0
	      --out ${out}/invalid/generate_bad_n)

# Issue 13, the return to the wire (SAFE): a wheel-diameter mismatch dead reckoning cannot see
# is nulled with the guidance sensor (the thesis' hand-back is 62 mm off, 0.20 m and stranded
# with 0.6 %); a wire not found halts with the drives kept, never a stranded host.
oa_sil_scenario_test(issue13/wheel_mismatch --outcome rejoined --collision false
		     --host-reacquired true --max-final-dev 0.005 --no-event host_stranded)
oa_sil_scenario_test(issue13/wheel_mismatch_stranded --outcome rejoined --collision false
		     --host-reacquired true --max-final-dev 0.005 --no-event host_stranded)
oa_sil_scenario_test(issue13/wire_not_found --outcome halted_cannot_pass --collision false
		     --event cannot_pass=wire_not_found --no-event host_stranded
		     --no-event drives_given)
# Chapter 9.3's response times with the 8031 timing model, and the modern unit's beside them.
add_test(NAME sil_thesis93_timing_8031
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_timing93.py --oa-sil $<TARGET_FILE:oa-sil>
		 --scenario ${sil_dir}/thesis93_timing.json --out ${out}/thesis93_timing)
set_tests_properties(sil_thesis93_timing_8031 PROPERTIES LABELS sil TIMEOUT 600)

# The thesis' experiments side by side (issue 16): `oa-sil thesis` runs every experiment with
# both policies once (the fixture), then one test per experiment checks the thesis'
# qualitative result from the summaries with its own rules, and the page is opened in headless
# Chromium. Label thesis: the system workflow (release build), as the campaign tests; about
# 2 minutes of runs on 2 cores.
set(thesis_ids fig832a fig832b fig832c fig832_listing t92_card t92_matt_black t92_gloss_white t92_markings
	       t92_spill t92_bars_default t92_bars_learned t93_timing t936 t938 t939
	       t94_accuracy t94_nowall t944 t945)
add_test(NAME thesis_report_runs_every_experiment
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_thesis.py run --oa-sil $<TARGET_FILE:oa-sil>
		 --scenarios ${sil_dir} --out ${out}/thesis)
set_tests_properties(thesis_report_runs_every_experiment PROPERTIES LABELS thesis TIMEOUT 3000
		     FIXTURES_SETUP thesis_report_dir)
foreach(id ${thesis_ids})
	add_test(NAME thesis_${id}
		 COMMAND ${Python3_EXECUTABLE} ${here}/check_thesis.py ${id} --out ${out}/thesis)
	set_tests_properties(thesis_${id} PROPERTIES LABELS thesis TIMEOUT 60
			     FIXTURES_REQUIRED thesis_report_dir)
endforeach()
add_test(NAME thesis_index_html_in_headless_chromium
	 COMMAND ${Python3_EXECUTABLE} ${here}/check_thesis_page.py --index ${out}/thesis/index.html
		 --out ${out}/thesis_chromium)
set_tests_properties(thesis_index_html_in_headless_chromium PROPERTIES LABELS thesis
		     TIMEOUT 300 FIXTURES_REQUIRED thesis_report_dir SKIP_RETURN_CODE 77)
