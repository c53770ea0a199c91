# Cameras of the harness: the seam (camera.hpp) and the geometric stand-in.
add_library(sil_camera STATIC geometric.cpp)
target_link_libraries(sil_camera PUBLIC sil_common)
target_include_directories(sil_camera PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(sil_camera)
