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

foreach(t fuzz_vision fuzz_pgm)
	target_compile_options(${t} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
	target_link_options(${t} PRIVATE -fsanitize=fuzzer)
	string(REPLACE "fuzz_" "" corpus ${t})
	file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/found_${corpus})
	add_test(NAME ${t}_bounded_run_finds_no_crash
		 COMMAND ${t} -max_total_time=${OA_FUZZ_SECONDS} -max_len=70000 -timeout=10
			 -rss_limit_mb=2048 -print_final_stats=1
			 ${CMAKE_CURRENT_BINARY_DIR}/found_${corpus}
			 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
		 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
	set_tests_properties(${t}_bounded_run_finds_no_crash PROPERTIES LABELS fuzz
			     TIMEOUT 300)
endforeach()
