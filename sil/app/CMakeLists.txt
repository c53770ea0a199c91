# oa-sil: one executable, one source file per command (cmd_<name>.cpp), each registering itself.
file(GLOB cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(SORT cmd_sources)
add_executable(oa-sil main.cpp ${cmd_sources} ${PROJECT_SOURCE_DIR}/sil/world/box2d_no_timers.cpp)
get_property(sil_libs GLOBAL PROPERTY OA_SIL_LIBS)
target_link_libraries(oa-sil PRIVATE ${sil_libs} oa_fw CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(oa-sil PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sil)
oa_host_warnings(oa-sil)
install(TARGETS oa-sil)
# Load only the shared libraries oa-sil calls into (start-up time, issue 15).
target_link_options(oa-sil PRIVATE -Wl,--as-needed)
