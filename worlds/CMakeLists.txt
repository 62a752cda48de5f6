# The canonical maps are every maps/NAME.map, compiled in, so that `rpb` needs no files beside it,
# and the sloped ones, maps/slopes/NAME.map, as "slopes/NAME".
file(GLOB RPB_MAP_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/maps/*.map)
file(GLOB RPB_SLOPED_MAP_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/maps/slopes/*.map)
set(RPB_MAP_ENTRIES "")
foreach(path IN LISTS RPB_MAP_FILES RPB_SLOPED_MAP_FILES)
  get_filename_component(map ${path} NAME_WE)
  if(path IN_LIST RPB_SLOPED_MAP_FILES)
    set(map "slopes/${map}")
  endif()
  file(READ ${path} text)
  string(APPEND RPB_MAP_ENTRIES "    {\"${map}\", R\"rpbmap(${text})rpbmap\"},\n")
endforeach()
configure_file(src/canonical_maps.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/canonical_maps.cpp @ONLY)

# Every source of the module, the worlds' own among them (a world is one header and one source).
file(GLOB RPB_WORLDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rpb_worlds ${RPB_WORLDS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/canonical_maps.cpp)
rpb_module(rpb_worlds worlds)
target_link_libraries(rpb_worlds PUBLIC Eigen3::Eigen PRIVATE rpb::physics fmt::fmt)
