# sil_telemetry: LCM sinks (live publisher, event-log writer) and the log reader of replay.
add_library(sil_telemetry STATIC telemetry.cpp observer.cpp serial_pty.cpp replay.cpp)
target_link_libraries(sil_telemetry PUBLIC oa_lcmtypes_cpp oa_lcmtypes_c oa_board_sil sil_common PkgConfig::LCM)
target_link_libraries(sil_telemetry PRIVATE nlohmann_json::nlohmann_json)
oa_sil_library(sil_telemetry)
