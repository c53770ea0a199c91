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
