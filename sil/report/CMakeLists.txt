# Outputs of a run: summary.json, the expect check and trajectory.png.
add_library(oa_sil_report STATIC summary.cpp trajectory.cpp)
target_link_libraries(oa_sil_report PUBLIC oa_sil_scenario nlohmann_json::nlohmann_json
		      ${OA_OPENCV_LIBS} oa_sil_imageio)
oa_sil_library(oa_sil_report)
