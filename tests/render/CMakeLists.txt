# The structured-light renderer: geometry, radiometry, auto-iris, determinism, and the
# firmware's vision pipeline on rendered frames.
oa_add_gtest(test_render SOURCES test_render.cpp LIBS sil_render oa_fw LABELS render)
