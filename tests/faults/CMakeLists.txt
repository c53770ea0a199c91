# Fault injection and the fault matrix (label faults, issue 14): each injected fault does what
# sil/README.md says (GoogleTest over the lock-step loop's observer), and every fault kind at
# three phases of an avoidance is detected within its bound, without a collision, stopped and
# not restarted (tools/fault_matrix.py; the table in tests/README.md). Geometric camera for
# every case, the rendered camera for the camera kinds, the bumper and a reset while turning.
oa_add_gtest(sil_fault_injection_test SOURCES test_fault_injection.cpp
	     LIBS sil_sim oa_sil_report LABELS faults sil)
if(NOT TARGET oa-sil)
	return()
endif()
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
foreach(phase following turning returning)
	add_test(NAME faults_matrix_geometric_${phase}
		 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/fault_matrix.py
			 --oa-sil $<TARGET_FILE:oa-sil> --out ${out}/geometric --phase ${phase}
			 --jobs 1)
	set_tests_properties(faults_matrix_geometric_${phase} PROPERTIES LABELS faults
			     TIMEOUT 900)
endforeach()
add_test(NAME faults_matrix_rendered_turning
	 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/fault_matrix.py
		 --oa-sil $<TARGET_FILE:oa-sil> --out ${out}/rendered --camera rendered
		 --camera-kinds --phase turning --jobs 1)
set_tests_properties(faults_matrix_rendered_turning PROPERTIES LABELS faults TIMEOUT 900)
