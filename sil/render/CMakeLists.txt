# sil_render: the structured-light renderer (the "rendered" camera) and its geometry report.
add_library(sil_render STATIC render.cpp geometry.cpp report.cpp)
target_link_libraries(sil_render PUBLIC ${OA_OPENCV_LIBS})
oa_sil_library(sil_render)
