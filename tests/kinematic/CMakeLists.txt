# The kinematic test world (a port of the thesis' Pascal model) driving the real fw/core/avoid.
# Each case writes its trail as an SVG under the build tree (kinematic_trails/).
oa_add_gtest(test_kinematic SOURCES world.cpp test_kinematic.cpp LIBS oa_fw LABELS kinematic)
target_compile_definitions(test_kinematic PRIVATE
			   OA_KINEMATIC_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/kinematic_trails")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kinematic_trails)
