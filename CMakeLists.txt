cmake_minimum_required(VERSION 3.16)
project(ppfc VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the installed layout's include/ and lib/ (controller/CMakeLists.txt, tests/install/)
include(GNUInstallDirs)

option(PPFC_BUILD_TESTS "Build the unit tests and benchmarks" ON)
option(PPFC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PPFC_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers)" OFF)

if(PPFC_SANITIZE OR PPFC_FUZZ)
  # the whole build, so that our code and its inline templates are checked alike
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PPFC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PPFC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

# warnings for our own targets only
add_library(ppfc_warnings INTERFACE)
target_compile_options(ppfc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# the libraries are position-independent, so that the Python module (python/) can link them
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(controller)
add_subdirectory(app)
unset(CMAKE_POSITION_INDEPENDENT_CODE)
# the Python module ppfc (python/, docs/python.md), when pybind11-dev is there
add_subdirectory(python)

if(PPFC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PPFC_BUILD_TESTS)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
