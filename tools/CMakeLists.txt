# The tools, installed beside oa-sil (cmake --install; tools/run-default installs into
# out/prefix). They find the generated LCM types in <prefix>/share/oa as in the build tree.
set(oa_tools oa-plot oa-spy oa-term)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oa-campaign)
	list(APPEND oa_tools oa-campaign)
endif()
list(TRANSFORM oa_tools PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
install(PROGRAMS ${oa_tools} TYPE BIN)
# What cmake --install needs built: oa-sil and the generated types (the jar where a JDK is).
add_custom_target(oa_install_set DEPENDS oa-sil oa_lcmtypes_py)
if(TARGET oa_lcmtypes_jar)
	add_dependencies(oa_install_set oa_lcmtypes_jar)
endif()
if(TARGET oa-sil-view)
	add_dependencies(oa_install_set oa-sil-view)
endif()

if(NOT OA_TESTS)
	return()
endif()
# Tool tests (table generators, plotting, terminal) add themselves from tools/<name>.cmake.
file(GLOB tool_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT tool_tests)
foreach(t IN LISTS tool_tests)
	include(${t})
endforeach()
