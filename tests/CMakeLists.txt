# Host test suites. Each folder under tests/ with a CMakeLists.txt adds its own tests.
# Labels: unit (firmware C tests), sil (scenarios through oa-sil), docs, format, tools, target;
# readme, campaign and thesis (whole-command tests) run in the system workflow, not in dev.
add_subdirectory(unit)
file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(child IN LISTS children)
	if(NOT child STREQUAL "unit" AND NOT child STREQUAL "target"
	   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
		add_subdirectory(${child})
	endif()
endforeach()

# The docs build: an undocumented public symbol or a broken page fails the suite.
find_package(Doxygen REQUIRED)
add_test(NAME docs_doxygen_no_warnings
	 COMMAND ${CMAKE_COMMAND} -E env OA_DOCS_OUT=${CMAKE_BINARY_DIR}/docs
		 OA_DOCS_MAIN=${PROJECT_SOURCE_DIR}/README.md
		 ${DOXYGEN_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Doxyfile
	 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_doxygen_no_warnings PROPERTIES LABELS docs)

# Formatting of the C and C++ sources (fw, sil, tests, tools) against the committed .clang-format.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME format_sources
	 COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
		 -P ${PROJECT_SOURCE_DIR}/tools/cmake/check_format.cmake)
set_tests_properties(format_sources PROPERTIES LABELS format)
