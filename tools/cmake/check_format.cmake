# cmake -DCLANG_FORMAT=<exe> -DROOT=<source dir> -P check_format.cmake
# Fails, naming the files, when any C or C++ source or header of the firmware (fw/), the
# harness (sil/), the tests (tests/) or the tools (tools/) differs from clang-format.
set(files "")
foreach(dir fw sil tests tools)
	file(GLOB_RECURSE found ${ROOT}/${dir}/*.c ${ROOT}/${dir}/*.h ${ROOT}/${dir}/*.cpp
	     ${ROOT}/${dir}/*.hpp)
	list(APPEND files ${found})
endforeach()
list(SORT files)
set(bad "")
foreach(f IN LISTS files)
	execute_process(COMMAND ${CLANG_FORMAT} --style=file:${ROOT}/.clang-format --dry-run -Werror ${f}
			RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
	if(NOT rc EQUAL 0)
		file(RELATIVE_PATH rel ${ROOT} ${f})
		list(APPEND bad ${rel})
	endif()
endforeach()
list(LENGTH files n)
if(bad)
	message(FATAL_ERROR "not clang-formatted (run clang-format -i on them): ${bad}")
endif()
message(STATUS "${n} C and C++ sources are clang-formatted")
