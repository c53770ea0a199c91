cmake_minimum_required(VERSION 3.25)
project(oa_unit VERSION 0.1.0 LANGUAGES C)

# Firmware: C99, freestanding-clean. Harness and host tests: C++17.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OA_WERROR "Treat warnings as errors" OFF)
option(OA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(OA_TESTS "Build the test suites (OFF: only the harness and tools, as tools/run-default)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/tools/cmake)
include(OaWarnings)
include(OaTesting)

# Adds every immediate sub-folder of DIR that holds a CMakeLists.txt, in sorted order, so that
# modules can be added without editing a shared list.
function(oa_add_subdirs dir)
	file(GLOB children LIST_DIRECTORIES true RELATIVE ${dir} ${dir}/*)
	list(SORT children)
	foreach(child IN LISTS children)
		if(IS_DIRECTORY ${dir}/${child} AND EXISTS ${dir}/${child}/CMakeLists.txt)
			add_subdirectory(${dir}/${child})
		endif()
	endforeach()
endfunction()

enable_testing()

if(CMAKE_CROSSCOMPILING)
	# Target build: the firmware alone, its board, and the unit tests that run under QEMU.
	add_subdirectory(fw)
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/target/CMakeLists.txt)
		add_subdirectory(tests/target)
	endif()
	return()
endif()

enable_language(CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(OA_SANITIZE)
	add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
			    -fno-omit-frame-pointer)
	add_link_options(-fsanitize=address,undefined)
endif()

find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter)

if(OA_FUZZ)
	# Fuzzing build (preset fuzz): only what the fuzz targets need, all of it instrumented.
	add_compile_options(-fsanitize=fuzzer-no-link)
	add_subdirectory(fw)
	add_subdirectory(tests/unit)
	add_subdirectory(tests/fuzz)
	return()
endif()

add_subdirectory(fw)
add_subdirectory(sil)
if(OA_TESTS)
	add_subdirectory(tests)
endif()
add_subdirectory(tools)
