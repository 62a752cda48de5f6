cmake_minimum_required(VERSION 3.22)
project(rpb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RPB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The executable, the tests and the install rules are for rpb built on its own; a project that
# adds rpb as a subdirectory gets the libraries only (docs/library.md).
option(RPB_BUILD_APPS "Build the rpb executable" ${PROJECT_IS_TOP_LEVEL})
option(RPB_BUILD_TESTS "Build the test suite (needs RPB_BUILD_APPS)" ${PROJECT_IS_TOP_LEVEL})
option(RPB_INSTALL "Install the libraries, headers, executable and the rpb CMake package" ${PROJECT_IS_TOP_LEVEL})
if(RPB_BUILD_TESTS AND NOT RPB_BUILD_APPS)
  message(FATAL_ERROR "RPB_BUILD_TESTS needs RPB_BUILD_APPS: the command-line tests run the rpb executable")
endif()
option(RPB_FUZZ "Build only the libraries and the libFuzzer targets of fuzz/, instrumented (needs clang)" OFF)

# The Python package `rpb` (python/, docs/python.md), on by default where pybind11 is found. It is
# built for Debian's /usr/bin/python3 where that exists (another python3 may come first on PATH)
# and installed by `cmake --install build --component python` into that interpreter's
# site-packages. Its extension module links the static libraries, so they are built with -fPIC.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the rpb package is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
if(RPB_BUILD_APPS AND NOT RPB_FUZZ)
  find_package(pybind11 CONFIG QUIET)
endif()
# An instrumented extension cannot be loaded by an uninstrumented interpreter: off under RPB_SANITIZE.
set(rpb_python_default OFF)
if(pybind11_FOUND AND NOT RPB_SANITIZE)
  set(rpb_python_default ON)
endif()
option(RPB_BUILD_PYTHON "Build the Python package (needs pybind11 and RPB_BUILD_APPS)" ${rpb_python_default})
if(RPB_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "RPB_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev) and RPB_BUILD_APPS")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Floating point stays IEEE-exact and identical between builds: no contraction into FMA, no
# fast-math. Assertions stay on in RelWithDebInfo (invariants are checked in the product).
# Designated initializers that leave fields at their defaults are the intended style.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers -ffp-contract=off)
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO} -O2")
if(RPB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RPB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RPB_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Bullet ships no usable imported target (docs/platform.md): rpb::bullet wraps FindBullet's result.
include(cmake/rpbBullet.cmake)

include(cmake/rpbModule.cmake)
set(RPB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rpb)
add_subdirectory(physics)
add_subdirectory(worlds)
add_subdirectory(learning)
add_subdirectory(runs)
if(RPB_FUZZ)
  # The command line's validators, which a fuzzer checks, are a library of apps/ (its only target
  # under RPB_FUZZ).
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(render)
if(RPB_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
endif()

if(RPB_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RPB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The rpb package for find_package(rpb COMPONENTS ...) (cmake/rpbConfig.cmake.in). rpb is 0.x:
# a new minor version may change the API, so only the same major and minor version is compatible.
if(RPB_INSTALL)
  include(CMakePackageConfigHelpers)
  configure_package_config_file(cmake/rpbConfig.cmake.in ${PROJECT_BINARY_DIR}/rpbConfig.cmake
                                INSTALL_DESTINATION ${RPB_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/rpbConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/rpbConfig.cmake ${PROJECT_BINARY_DIR}/rpbConfigVersion.cmake
                cmake/rpbBullet.cmake cmake/rpbOpenCV.cmake
          DESTINATION ${RPB_INSTALL_CMAKEDIR})
endif()
