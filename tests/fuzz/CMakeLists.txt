# libFuzzer targets (preset fuzz: clang, OA_FUZZ=ON, ASan + UBSan). Each has a committed seed
# corpus in corpus/<target>; the ctest runs are bounded (max_total_time) and labelled fuzz.
# New inputs found go to the build tree, never to the source tree.
if(NOT OA_FUZZ)
	return()
endif()
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
	message(FATAL_ERROR "OA_FUZZ needs clang (use the fuzz preset)")
endif()
set(OA_FUZZ_SECONDS 20 CACHE STRING "Seconds each bounded fuzz ctest runs")

add_executable(fuzz_vision fuzz_vision.c)
target_link_libraries(fuzz_vision PRIVATE oa_fw)

add_executable(fuzz_pgm fuzz_pgm.cpp ${PROJECT_SOURCE_DIR}/sil/pgm/pgm.cpp)
target_include_directories(fuzz_pgm PRIVATE ${PROJECT_SOURCE_DIR}/sil)
target_link_libraries(fuzz_pgm PRIVATE oa_fw)

# The harness's parsers (issue 14): the scenario parser, the LCM log reader, decoders and
# replay, and the firmware's terminal key handling. They compile the sil sources they need
# here (the fuzz build has no sil/ tree), all instrumented.
set(sil ${PROJECT_SOURCE_DIR}/sil)
find_package(nlohmann_json 3 REQUIRED)
find_path(OA_FUZZ_CLI11_DIR CLI/CLI.hpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)

set(schema_cpp ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp)
add_custom_command(OUTPUT ${schema_cpp}
	COMMAND ${CMAKE_COMMAND} -DIN=${sil}/scenario/schema.json -DOUT=${schema_cpp}
		-P ${sil}/scenario/embed_schema.cmake
	DEPENDS ${sil}/scenario/schema.json ${sil}/scenario/embed_schema.cmake)
add_library(fuzz_sil_scenario STATIC ${sil}/scenario/scenario.cpp
	    ${sil}/scenario/schema_validator.cpp ${schema_cpp})
target_include_directories(fuzz_sil_scenario PUBLIC ${sil})
target_include_directories(fuzz_sil_scenario SYSTEM PUBLIC ${OA_FUZZ_CLI11_DIR})
target_link_libraries(fuzz_sil_scenario PUBLIC nlohmann_json::nlohmann_json)

set(lcm_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/lcmgen)
set(lcm_types scan_t avoid_t motor_t event_t sim_truth_t sim_frame_t fw_io_t)
set(lcm_files "")
set(lcm_hpp ${lcm_gen_dir}/oa/fw_io_record_t.hpp)
foreach(t IN LISTS lcm_types)
	list(APPEND lcm_files ${sil}/lcmtypes/${t}.lcm)
	list(APPEND lcm_hpp ${lcm_gen_dir}/oa/${t}.hpp)
endforeach()
add_custom_command(OUTPUT ${lcm_hpp}
	COMMAND ${CMAKE_COMMAND} -E make_directory ${lcm_gen_dir}
	COMMAND ${LCM_GEN} -x --cpp-hpath ${lcm_gen_dir} ${lcm_files}
	DEPENDS ${lcm_files} VERBATIM)
add_custom_target(fuzz_lcm_gen DEPENDS ${lcm_hpp})
add_library(fuzz_sil_replay STATIC ${sil}/telemetry/telemetry.cpp ${sil}/telemetry/observer.cpp
	    ${sil}/telemetry/replay.cpp ${sil}/sim/firmware.cpp ${sil}/sim/fw_config.cpp
	    ${sil}/world/vehicle.cpp ${sil}/world/noise.cpp)
add_dependencies(fuzz_sil_replay fuzz_lcm_gen)
target_include_directories(fuzz_sil_replay SYSTEM PUBLIC ${lcm_gen_dir})
target_link_libraries(fuzz_sil_replay PUBLIC fuzz_sil_scenario oa_board_sil oa_fw PkgConfig::LCM)

add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE fuzz_sil_scenario)
add_executable(fuzz_replay fuzz_replay.cpp)
target_link_libraries(fuzz_replay PRIVATE fuzz_sil_replay)
# The terminal target's rig (the motor-board emulator behind the PIA) is the harness, not the
# code under test: it keeps ASan + UBSan but no coverage instrumentation, so the fuzzer's
# feedback is the firmware's and each input runs about twice as fast (the emulators' compare
# tracing was more than half of each run: tests/README.md "Fuzzing the harness").
add_library(fuzz_rig_hw STATIC ${sil}/hw/hctl1100.cpp ${sil}/hw/pia8255.cpp ${sil}/hw/motor.cpp
	    ${sil}/hw/motor_board.cpp)
target_include_directories(fuzz_rig_hw PUBLIC ${sil})
target_compile_options(fuzz_rig_hw PRIVATE -fno-sanitize=fuzzer-no-link)
target_link_libraries(fuzz_rig_hw PUBLIC oa_fw)
add_executable(fuzz_terminal fuzz_terminal.cpp)
target_link_libraries(fuzz_terminal PRIVATE fuzz_rig_hw oa_board_sil oa_fw)

# Per target: the longest input (a log needs room for a few hundred records; the terminal runs
# one 1 ms step a byte), and a dictionary where there is one.
set(fuzz_max_len_fuzz_vision 70000)
set(fuzz_max_len_fuzz_pgm 70000)
set(fuzz_max_len_fuzz_scenario 8192)
set(fuzz_max_len_fuzz_replay 65536)
set(fuzz_max_len_fuzz_terminal 256)
set(fuzz_dict_fuzz_scenario -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)

foreach(t fuzz_vision fuzz_pgm fuzz_scenario fuzz_replay fuzz_terminal)
	target_compile_options(${t} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
	target_link_options(${t} PRIVATE -fsanitize=fuzzer)
	string(REPLACE "fuzz_" "" corpus ${t})
	file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/found_${corpus})
	add_test(NAME ${t}_bounded_run_finds_no_crash
		 COMMAND ${t} -max_total_time=${OA_FUZZ_SECONDS} -max_len=${fuzz_max_len_${t}}
			 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1
			 ${fuzz_dict_${t}}
			 ${CMAKE_CURRENT_BINARY_DIR}/found_${corpus}
			 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
		 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
	set_tests_properties(${t}_bounded_run_finds_no_crash PROPERTIES LABELS fuzz
			     TIMEOUT 300)
endforeach()
