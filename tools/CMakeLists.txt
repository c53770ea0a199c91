# Tool tests (table generators, plotting, terminal) add themselves from tools/<name>.cmake.
file(GLOB tool_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT tool_tests)
foreach(t IN LISTS tool_tests)
	include(${t})
endforeach()
