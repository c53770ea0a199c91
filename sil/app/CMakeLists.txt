# oa-sil: one executable, one source file per command (cmd_<name>.cpp), each registering itself.
file(GLOB cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(SORT cmd_sources)

# The version and the git commit, at configure time (oa-sil --version). Re-configures when
# HEAD or its branch moves; "unknown" when the source is not a git checkout.
set(OA_GIT_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
	execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
			WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE commit
			OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
	if(rc EQUAL 0 AND commit MATCHES "^[0-9a-f]+$")
		set(OA_GIT_COMMIT ${commit})
		execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
				WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ref
				OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
		foreach(name HEAD ${ref})
			execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute
					--git-path ${name}
					WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE p
					OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
			if(EXISTS "${p}")
				set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${p})
			endif()
		endforeach()
	endif()
endif()
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/gen/oa_sil_version.hpp @ONLY)

add_executable(oa-sil main.cpp ${cmd_sources} ${PROJECT_SOURCE_DIR}/sil/world/box2d_no_timers.cpp)
get_property(sil_libs GLOBAL PROPERTY OA_SIL_LIBS)
target_link_libraries(oa-sil PRIVATE ${sil_libs} oa_fw CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(oa-sil PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/sil
			   ${CMAKE_CURRENT_BINARY_DIR}/gen)
oa_host_warnings(oa-sil)
install(TARGETS oa-sil)
# Load only the shared libraries oa-sil calls into (start-up time, issue 15).
target_link_options(oa-sil PRIVATE -Wl,--as-needed)
