# Telemetry: sinks, log reader, conversions (gtest); tools and lcm-spy tests: tools/telemetry.cmake.
oa_add_gtest(telemetry_test SOURCES test_telemetry.cpp LIBS sil_telemetry LABELS "sil;telemetry")

# A synthetic telemetry stream through the real observer and sinks, for the tool tests that
# must not depend on a whole simulated run (lcm-spy decoding, oa-plot on every channel).
add_executable(oa_telemetry_demo telemetry_demo.cpp)
find_path(OA_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
target_include_directories(oa_telemetry_demo SYSTEM PRIVATE ${OA_CLI11_INCLUDE_DIR})
target_link_libraries(oa_telemetry_demo PRIVATE sil_telemetry)
oa_host_warnings(oa_telemetry_demo)
oa_add_gtest(telemetry_replay_test SOURCES test_replay.cpp LIBS sil_telemetry
	     LABELS "sil;telemetry")
