# The harness's world, camera, host and board (GoogleTest).
oa_add_gtest(sil_world_test SOURCES test_world.cpp LIBS sil_world LABELS sil)
