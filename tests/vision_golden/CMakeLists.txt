# Golden vectors of the vision pipeline (tests/vectors, made by the Python reference in
# tests/ref) run through oa-sil detect, plus its bad-input handling.
if(NOT TARGET oa-sil)
	return()
endif()
set(vectors ${PROJECT_SOURCE_DIR}/tests/vectors)

add_test(NAME vision_golden_vectors_match_the_reference
	 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_detect.py
		 $<TARGET_FILE:oa-sil> ${vectors})
add_test(NAME vision_golden_vectors_are_reproducible
	 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reproducible.py
		 ${PROJECT_SOURCE_DIR}/tests/ref/gen_vectors.py ${vectors}
		 ${CMAKE_CURRENT_BINARY_DIR}/regenerated)
add_test(NAME vision_detect_rejects_bad_input
	 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_detect_errors.py
		 $<TARGET_FILE:oa-sil> ${vectors}/sample_frame.pgm ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(vision_golden_vectors_match_the_reference vision_golden_vectors_are_reproducible
		     vision_detect_rejects_bad_input PROPERTIES LABELS "vision;golden" TIMEOUT 300)

# Calibration: the learn sequence on 8-frame sets against the reference's template.
find_package(nlohmann_json 3 REQUIRED)
add_executable(vision_learn_golden learn_golden.cpp)
target_link_libraries(vision_learn_golden PRIVATE oa_sil_pgm oa_fw nlohmann_json::nlohmann_json)
oa_host_warnings(vision_learn_golden)
add_test(NAME vision_golden_calibration_matches_the_reference
	 COMMAND vision_learn_golden ${vectors})
set_tests_properties(vision_golden_calibration_matches_the_reference PROPERTIES
		     LABELS "vision;golden" TIMEOUT 120)
