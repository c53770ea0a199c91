# The firmware's vision core on the 8031 (SDCC + uCsim s51): a project of its own, configured
# with tools/cmake/sdcc-mcs51.cmake by tests/target (ExternalProject), since one CMake build
# has one C compiler. Builds scan51.ihx: one oa_vision_scan() of the benchmark frame.
cmake_minimum_required(VERSION 3.25)
project(oa_mcs51 C)

if(NOT CMAKE_C_COMPILER_ID STREQUAL "SDCC")
	message(FATAL_ERROR "configure with --toolchain tools/cmake/sdcc-mcs51.cmake")
endif()
get_filename_component(OA_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

# Run-time helpers of SDCC's library, compiled for --xstack (see the toolchain file).
get_filename_component(sdcc_bin ${CMAKE_C_COMPILER} DIRECTORY)
find_path(SDCC_LIB_SRC _mullong.c HINTS ${sdcc_bin}/../share/sdcc/lib/src
	  PATHS /usr/share/sdcc/lib/src REQUIRED NO_CMAKE_FIND_ROOT_PATH)
set(helpers _mullong _mulint _divuint _moduint _divsint _modsint _divulong _modulong __memcpy
    _gptrget _gptrput _bp bpx _spx _startup)
list(TRANSFORM helpers PREPEND ${SDCC_LIB_SRC}/)
list(TRANSFORM helpers APPEND .c)

add_executable(scan51 scan51.c ${OA_ROOT}/tests/target/scan/scan_run.c
	       ${OA_ROOT}/fw/core/vision/vision.c ${helpers})
target_include_directories(scan51 PRIVATE ${OA_ROOT}/fw/include ${OA_ROOT}/tests/target/scan)
# Linked after our own objects, so only what they do not define comes from the library.
target_link_options(scan51 PRIVATE -L${SDCC_LIB_SRC}/../large)
