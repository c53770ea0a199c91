# sil_view: the live view of a run (oa-sil run --view / --video / --gif): the observer that
# draws it with trajectory.png's drawing and the letterbox plot, and the client of the viewer
# process. oa-sil-view: that process (window: OpenCV highgui; video: OpenCV videoio; GIF:
# giflib), built only where those are installed (tools/setup.sh --view) and put beside oa-sil.
add_library(sil_view STATIC live_view.cpp viewer_process.cpp)
target_link_libraries(sil_view PUBLIC oa_sil_report sil_render_scenario sil_camera oa_board_sil
		      ${OA_OPENCV_LIBS})
oa_sil_library(sil_view)

foreach(m highgui videoio)
	if(NOT TARGET opencv_${m})
		find_library(OPENCV_${m}_LIB opencv_${m})
		if(OPENCV_${m}_LIB)
			add_library(opencv_${m} UNKNOWN IMPORTED)
			set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION
					      ${OPENCV_${m}_LIB} INTERFACE_INCLUDE_DIRECTORIES
					      ${OPENCV_INCLUDE_DIR})
		endif()
	endif()
endforeach()
find_package(GIF 5.1 QUIET)
if(TARGET opencv_highgui AND TARGET opencv_videoio AND GIF_FOUND)
	add_executable(oa-sil-view viewer.cpp)
	target_link_libraries(oa-sil-view PRIVATE opencv_highgui opencv_videoio opencv_imgproc
			      opencv_core GIF::GIF)
	oa_host_warnings(oa-sil-view)
	set_target_properties(oa-sil-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY
				${CMAKE_BINARY_DIR}/sil/app)
	install(TARGETS oa-sil-view)
	set(OA_SIL_VIEW_BUILT ON CACHE INTERNAL "oa-sil-view is built")
else()
	message(STATUS "oa-sil-view not built (needs OpenCV highgui and videoio and giflib: "
		       "tools/setup.sh --view); oa-sil run --view/--video/--gif will say so")
	set(OA_SIL_VIEW_BUILT OFF CACHE INTERNAL "oa-sil-view is built")
endif()
