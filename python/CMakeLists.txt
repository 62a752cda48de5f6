# The Python package `rpb` (docs/python.md): the extension module rpb._rpb (src/, pybind11 over
# the libraries) and the pure-Python package (rpb/: the Gymnasium-style environments, the vector
# environment, the learners). The build tree holds a complete package in python/ (the tests import
# it from there); `cmake --install build --component python` installs it into the interpreter's
# site-packages (RPB_PYTHON_INSTALL_DIR), where `import rpb` works from any folder. The component
# is left out of a plain `cmake --install`, which installs under the prefix only.
pybind11_add_module(rpb_python MODULE src/module.cpp src/world_binding.cpp src/learning_binding.cpp)
set(RPB_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/rpb)
set_target_properties(rpb_python PROPERTIES OUTPUT_NAME _rpb LIBRARY_OUTPUT_DIRECTORY ${RPB_PYTHON_PACKAGE_DIR})
target_compile_definitions(rpb_python PRIVATE RPB_VERSION="${PROJECT_VERSION}")
target_link_libraries(rpb_python PRIVATE rpb::runs rpb::render rpb::learning rpb::worlds fmt::fmt)

file(GLOB RPB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rpb/*.py)
set(copied)
foreach(source IN LISTS RPB_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${RPB_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${RPB_PYTHON_PACKAGE_DIR}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${RPB_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${source} COMMENT "Copying rpb/${name}")
  list(APPEND copied ${RPB_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(rpb_python_files ALL DEPENDS ${copied})
add_dependencies(rpb_python rpb_python_files)

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(RPB_PYTHON_INSTALL_DIR ${platlib} CACHE PATH "Where `cmake --install --component python` puts the rpb package")
install(TARGETS rpb_python LIBRARY DESTINATION ${RPB_PYTHON_INSTALL_DIR}/rpb COMPONENT python EXCLUDE_FROM_ALL)
install(FILES ${RPB_PYTHON_SOURCES} DESTINATION ${RPB_PYTHON_INSTALL_DIR}/rpb COMPONENT python EXCLUDE_FROM_ALL)
