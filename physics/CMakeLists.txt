add_library(rpb_physics src/scene.cpp)
add_library(rpb::physics ALIAS rpb_physics)
target_include_directories(rpb_physics PUBLIC include)
target_link_libraries(rpb_physics PRIVATE rpb_bullet)
