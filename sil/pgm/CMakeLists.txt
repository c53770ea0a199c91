# Binary PGM (P5) frames of the camera: 256 x 256, 8 bit. Used by oa-sil detect and the fuzzer.
add_library(oa_sil_pgm STATIC pgm.cpp)
oa_sil_library(oa_sil_pgm)
