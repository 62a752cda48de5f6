add_library(rpb_physics src/scene.cpp)
rpb_module(rpb_physics physics)
target_link_libraries(rpb_physics PRIVATE rpb::bullet)
