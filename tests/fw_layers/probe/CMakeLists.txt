# Probe project of the layering tests: the real fw/ tree, plus one source added to one layer
# library (PROBE_LAYER, PROBE_SRC). Only that library is built (run_probe.cmake).
cmake_minimum_required(VERSION 3.25)
project(oa_fw_layers_probe C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
include(${OA_ROOT}/tools/cmake/OaWarnings.cmake)
add_subdirectory(${OA_ROOT}/fw fw)
target_sources(oa_fw_${PROBE_LAYER} PRIVATE ${PROBE_SRC})
