# The harness's world, camera, host and board (GoogleTest).
oa_add_gtest(sil_world_test SOURCES test_world.cpp LIBS sil_world LABELS sil)
oa_add_gtest(sil_camera_test SOURCES test_camera.cpp LIBS sil_camera oa_board_sil oa_fw LABELS sil)
oa_add_gtest(sil_board_test SOURCES test_board.cpp LIBS oa_board_sil oa_fw LABELS sil)
oa_add_gtest(sil_sim_test SOURCES test_sim.cpp LIBS sil_sim LABELS sil)
oa_add_gtest(sil_fw_overrides_test SOURCES test_fw_overrides.cpp LIBS sil_sim LABELS sil)
oa_add_gtest(sil_noise_test SOURCES test_noise.cpp LIBS sil_world LABELS sil)
oa_add_gtest(sil_overrides_test SOURCES test_overrides.cpp LIBS sil_sim LABELS sil)
