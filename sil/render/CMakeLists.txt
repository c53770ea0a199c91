# sil_render: the structured-light renderer (the "rendered" camera) and its geometry report;
# it needs only the camera seam and OpenCV. sil_render_scenario turns a scenario into a scene
# for the commands that render without running the simulation.
add_library(sil_render STATIC render.cpp geometry.cpp report.cpp plot.cpp)
target_link_libraries(sil_render PUBLIC sil_common ${OA_OPENCV_LIBS} oa_sil_imageio)
oa_sil_library(sil_render)

add_library(sil_render_scenario STATIC scenario_scene.cpp)
target_link_libraries(sil_render_scenario PUBLIC sil_render oa_sil_scenario)
oa_sil_library(sil_render_scenario)
