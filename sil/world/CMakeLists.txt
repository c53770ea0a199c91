# The Box2D world: vehicle, obstacles, walls, contacts.
add_library(sil_world STATIC noise.cpp vehicle.cpp world.cpp)
target_link_libraries(sil_world PUBLIC box2d::box2d oa_sil_scenario)
target_include_directories(sil_world PUBLIC ${PROJECT_SOURCE_DIR}/sil)
oa_sil_library(sil_world)
