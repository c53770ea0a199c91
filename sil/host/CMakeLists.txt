# The host navigation computer: wire pick-up and line follower on the host side of the bus.
add_library(sil_host STATIC host.cpp)
target_include_directories(sil_host PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(sil_host)
