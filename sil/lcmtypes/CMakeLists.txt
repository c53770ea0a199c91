# LCM message types of the telemetry (package oa, one type per channel: see README.md).
# lcm-gen runs at build time and writes C, C++, Java and Python bindings into the build tree:
#   oa_lcmtypes_c    C library (oa_<type>.h), linked against LCM
#   oa_lcmtypes_cpp  header-only C++ (oa/<type>.hpp)
#   oa_lcmtypes_jar  ${OA_LCMTYPES_JAR}: the compiled Java classes for lcm-spy (tools/oa-spy);
#                    only where a JDK is found (the test set of tools/setup.sh brings one)
#   oa_lcmtypes_py   ${OA_LCMTYPES_PYDIR}/oa/*.py for the Python tools (tools/oa-plot)
# Installed as <prefix>/share/oa/java/oa_lcmtypes.jar and <prefix>/share/oa/python/oa/.
find_program(LCM_GEN lcm-gen REQUIRED)
set(types scan_t avoid_t motor_t event_t sim_truth_t sim_frame_t fw_io_t fw_io_record_t)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(lcm_files "")
set(c_src "")
set(c_hdr "")
set(cpp_hdr "")
set(java_src "")
set(py_src ${gen}/py/oa/__init__.py)
foreach(t IN LISTS types)
	list(APPEND c_src ${gen}/c/oa_${t}.c)
	list(APPEND c_hdr ${gen}/c/oa_${t}.h)
	list(APPEND cpp_hdr ${gen}/cpp/oa/${t}.hpp)
	list(APPEND java_src ${gen}/java/oa/${t}.java)
	list(APPEND py_src ${gen}/py/oa/${t}.py)
endforeach()
# fw_io_record_t is declared in fw_io_t.lcm.
foreach(t scan_t avoid_t motor_t event_t sim_truth_t sim_frame_t fw_io_t)
	list(APPEND lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/${t}.lcm)
endforeach()

add_custom_command(
	OUTPUT ${c_src} ${c_hdr} ${cpp_hdr} ${java_src} ${py_src}
	COMMAND ${CMAKE_COMMAND} -E rm -rf ${gen}
	COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/c ${gen}/cpp ${gen}/java ${gen}/py
	COMMAND ${LCM_GEN} -c --c-cpath ${gen}/c --c-hpath ${gen}/c -x --cpp-hpath ${gen}/cpp
		-j --jpath ${gen}/java -p --ppath ${gen}/py ${lcm_files}
	DEPENDS ${lcm_files}
	COMMENT "lcm-gen: oa telemetry types (C, C++, Java, Python)"
	VERBATIM)

add_library(oa_lcmtypes_c STATIC ${c_src})
target_include_directories(oa_lcmtypes_c SYSTEM PUBLIC ${gen}/c)
target_link_libraries(oa_lcmtypes_c PUBLIC PkgConfig::LCM)
set_target_properties(oa_lcmtypes_c PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_custom_target(oa_lcmtypes_gen DEPENDS ${cpp_hdr} ${py_src})
# SYSTEM: the generated code is not ours and does not pass -Wpedantic -Werror.
add_library(oa_lcmtypes_cpp INTERFACE)
add_dependencies(oa_lcmtypes_cpp oa_lcmtypes_gen)
target_include_directories(oa_lcmtypes_cpp SYSTEM INTERFACE ${gen}/cpp)
target_link_libraries(oa_lcmtypes_cpp INTERFACE PkgConfig::LCM)

set(OA_LCMTYPES_PYDIR ${gen}/py)
set(OA_LCMTYPES_PYDIR ${OA_LCMTYPES_PYDIR} CACHE INTERNAL "Python path of the oa LCM types")
add_custom_target(oa_lcmtypes_py ALL DEPENDS ${py_src})
install(DIRECTORY ${gen}/py/oa DESTINATION share/oa/python)

if(OA_TESTS)
	find_package(Java COMPONENTS Development REQUIRED)
else()
	find_package(Java COMPONENTS Development)
endif()
if(NOT Java_FOUND)
	message(STATUS "no JDK: the oa LCM type jar (lcm-spy, tools/oa-spy) is not built")
	return()
endif()
include(UseJava)
execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --variable=classpath lcm-java
		OUTPUT_VARIABLE OA_LCM_JAR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OA_LCM_JAR}")
	find_file(OA_LCM_JAR lcm.jar PATHS /usr/share/java REQUIRED)
endif()
set(OA_LCM_JAR ${OA_LCM_JAR} CACHE FILEPATH "LCM's Java library (lcm.jar)" FORCE)

# The Java classes, compiled against lcm.jar, in one jar that lcm-spy loads.
set(OA_LCMTYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/oa_lcmtypes.jar)
set(OA_LCMTYPES_JAR ${OA_LCMTYPES_JAR} CACHE INTERNAL "jar of the oa LCM types")
set(classes ${CMAKE_CURRENT_BINARY_DIR}/classes)
add_custom_command(
	OUTPUT ${OA_LCMTYPES_JAR}
	COMMAND ${CMAKE_COMMAND} -E rm -rf ${classes}
	COMMAND ${CMAKE_COMMAND} -E make_directory ${classes}
	COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${OA_LCM_JAR} -d ${classes}
		${java_src}
	COMMAND ${Java_JAR_EXECUTABLE} cf ${OA_LCMTYPES_JAR} -C ${classes} .
	DEPENDS ${java_src}
	COMMENT "javac + jar: ${OA_LCMTYPES_JAR}"
	VERBATIM)
add_custom_target(oa_lcmtypes_jar ALL DEPENDS ${OA_LCMTYPES_JAR})
install(FILES ${OA_LCMTYPES_JAR} DESTINATION share/oa/java OPTIONAL)
