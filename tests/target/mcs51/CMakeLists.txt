# The firmware's vision core on the 8031 (SDCC + uCsim s51): a project of its own, configured
# with tools/cmake/sdcc-mcs51.cmake by tests/target (ExternalProject), since one CMake build
# has one C compiler. Builds scan51.ihx: one oa_framestore_scan() of the benchmark frame.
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
	       ${OA_ROOT}/fw/core/vision/vision.c ${OA_ROOT}/fw/drivers/framestore.c ${helpers})
# The firmware's per-layer include directories (fw/CMakeLists.txt).
set(OA_FW_INCLUDES ${OA_ROOT}/fw/include/core ${OA_ROOT}/fw/include/drivers
    ${OA_ROOT}/fw/include/app)
target_include_directories(scan51 PRIVATE ${OA_FW_INCLUDES} ${OA_ROOT}/tests/target/scan)
# Linked after our own objects, so only what they do not define comes from the library.
target_link_options(scan51 PRIVATE -L${SDCC_LIB_SRC}/../large)

# How much of the rest of the firmware the 8031 could hold: every firmware source SDCC 4.2
# compiles, linked into one image with the scan program (sdld keeps every module it is given,
# so the image's ROM size in fw51_all.mem is their sum). fw/app/app.c is left out: SDCC's
# mcs51 port cannot return a struct by value ("error 54: Function cannot return aggregate",
# app.c's scan_flags()), which C99 allows.
file(GLOB_RECURSE fw_sources ${OA_ROOT}/fw/core/*.c ${OA_ROOT}/fw/drivers/*.c ${OA_ROOT}/fw/app/*.c)
list(REMOVE_ITEM fw_sources ${OA_ROOT}/fw/app/app.c)
list(SORT fw_sources)
# Not part of "all": a firmware change SDCC cannot compile must not break the target build;
# tests/target builds it in a step that may fail, and the ctest reports what happened.
add_executable(fw51_all EXCLUDE_FROM_ALL scan51.c ${OA_ROOT}/tests/target/scan/scan_run.c ${fw_sources} ${helpers})
target_include_directories(fw51_all PRIVATE ${OA_FW_INCLUDES} ${OA_ROOT}/tests/target/scan)
target_link_options(fw51_all PRIVATE -L${SDCC_LIB_SRC}/../large)
