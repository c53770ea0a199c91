# The structured-light renderer: geometry, radiometry, auto-iris, determinism, and the
# firmware's vision pipeline on rendered frames (test_render); the thesis 9.2 objects met on
# an approach at the renderer level (test_thesis92).
oa_add_gtest(test_render SOURCES test_render.cpp LIBS sil_render oa_fw LABELS render)
oa_add_gtest(test_thesis92 SOURCES test_thesis92.cpp LIBS sil_render oa_fw LABELS render)
