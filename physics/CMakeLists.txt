add_library(rpb_physics src/planar.cpp src/planar_system.cpp src/scene.cpp)
rpb_module(rpb_physics physics)
target_link_libraries(rpb_physics PRIVATE rpb::bullet)
