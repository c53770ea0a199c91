# Toolchain: the 8031 (MCS-51) with SDCC 4.2, as the thesis' board had it: 128 bytes of
# internal RAM, code and data in external memory.
#   --model-large   every variable in external RAM (the vision result alone is about 0.9 KiB)
#   --stack-auto    reentrant functions: SDCC cannot call a function through a pointer with
#                   more than a few bytes of arguments otherwise (error 92), and the HAL's
#                   read_line op takes ten
#   --xstack        their parameters and locals on a 256-byte stack in paged external RAM:
#                   on the 128-byte internal stack one scan overflows it (SP reaches 0xA1)
# Debian's SDCC ships no --xstack build of its run-time library; tests/target/mcs51 compiles
# the few helpers it needs from SDCC's library sources with these same flags.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_C_COMPILER sdcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_C_FLAGS_INIT "-mmcs51 --std-c99 --iram-size 128 --model-large --stack-auto --xstack")
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "-mmcs51 --iram-size 128 --model-large --stack-auto --xstack --code-size 65536 --xram-size 65536")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
