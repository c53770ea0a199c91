# The software-in-the-loop harness (C++17). Libraries under sil/<part>/ register themselves for
# the oa-sil executable with oa_sil_library(<target>); sil/app builds oa-sil from them.
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
	find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
	add_library(CLI11::CLI11 INTERFACE IMPORTED)
	set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${CLI11_INCLUDE_DIR})
endif()

# Debian's lean OpenCV packages ship no CMake config: fall back to the headers and libraries.
find_package(OpenCV 4 QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
	find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
	foreach(m core imgproc imgcodecs)
		find_library(OPENCV_${m}_LIB opencv_${m} REQUIRED)
		add_library(opencv_${m} UNKNOWN IMPORTED)
		set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION ${OPENCV_${m}_LIB}
				      INTERFACE_INCLUDE_DIRECTORIES ${OPENCV_INCLUDE_DIR})
	endforeach()
endif()
# No imgcodecs in the harness (it alone loads about 120 shared libraries at every start): the
# harness writes its pictures through sil/imageio; a test that reads one back links it itself.
set(OA_OPENCV_LIBS opencv_core opencv_imgproc)

# LCM 1.3.1 ships no CMake config either; its pkg-config file needs glib's.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)

function(oa_sil_library target)
	target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/sil)
	oa_host_warnings(${target})
	set_property(GLOBAL APPEND PROPERTY OA_SIL_LIBS ${target})
endfunction()

foreach(part common pgm imageio hw camera world render scenario host sim lcmtypes telemetry report
	     view)
	if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
		add_subdirectory(${part})
	endif()
endforeach()
add_subdirectory(app)
