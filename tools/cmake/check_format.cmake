# cmake -DCLANG_FORMAT=<exe> -DROOT=<source dir> -P check_format.cmake
# Fails, naming the files, when any C source or header under fw/ differs from clang-format.
file(GLOB_RECURSE files ${ROOT}/fw/*.c ${ROOT}/fw/*.h)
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
message(STATUS "${n} firmware sources are clang-formatted")
