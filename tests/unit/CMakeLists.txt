# The tiny C test runner shared by every firmware unit test (host and target).
add_library(oa_test STATIC oa_test.c)
target_include_directories(oa_test PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
