# Picture files without OpenCV's imgcodecs (libpng, and PGM/PPM by hand): see image_file.hpp.
find_package(PNG REQUIRED)
add_library(oa_sil_imageio STATIC image_file.cpp)
target_link_libraries(oa_sil_imageio PUBLIC opencv_core PRIVATE PNG::PNG)
oa_sil_library(oa_sil_imageio)
