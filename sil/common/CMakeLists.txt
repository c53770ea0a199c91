# sil_common: the harness's shared error types (error.hpp) and units (units.hpp). Header-only,
# below every other sil/ library; it depends on nothing.
add_library(sil_common INTERFACE)
target_include_directories(sil_common INTERFACE ${PROJECT_SOURCE_DIR}/sil)
