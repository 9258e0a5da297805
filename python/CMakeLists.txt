# The Python module ppfc (docs/python.md): a package, python/ppfc/__init__.py, around the
# extension ppfc._core (pybind11) that links the controller library and the testbed's
# libraries. Built when Debian's pybind11-dev is there (scripts/setup.sh installs it); the
# package is laid out in build/python/ppfc, so PYTHONPATH=build/python imports it, and
# installed by cmake --install into PPFC_PYTHON_INSTALL_DIR under the prefix.
if(PPFC_SANITIZE OR PPFC_FUZZ)
  # an instrumented extension does not load into an uninstrumented python3
  message(STATUS "ppfc Python module: not built under the sanitizers")
  set(PPFC_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter: the one its python3-numpy, python3-pytest and pybind11-dev are for
  # (another python3 first on PATH, a pyenv shim, has none of them)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "ppfc Python module: not built (needs pybind11-dev and python3-dev)")
  set(PPFC_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(PPFC_PYTHON_BUILT ON PARENT_SCOPE)

set(package_dir ${CMAKE_BINARY_DIR}/python/ppfc)
pybind11_add_module(ppfc_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/registry.cpp
  src/run_tables.cpp
  src/run.cpp
  src/studies.cpp
  src/controller.cpp
  src/controller_types.cpp)
set_target_properties(ppfc_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(ppfc_python PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(ppfc_python PRIVATE ppfc::testbed ppfc_warnings)

# the pure-Python part beside the extension, copied at configure time (an edit reconfigures)
configure_file(ppfc/__init__.py ${package_dir}/__init__.py COPYONLY)

# where cmake --install puts the package: the prefix's site folder as this Python names it
# (lib/python3.11/dist-packages on Debian, which its python3 reads under /usr/local)
if(NOT PPFC_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sys, sysconfig; print('lib/python%d.%d/%s' % (sys.version_info[:2] + (('dist-packages' if 'dist-packages' in sysconfig.get_path('platlib') else 'site-packages'),)))"
    OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(PPFC_PYTHON_INSTALL_DIR ${site} CACHE STRING "the package's folder under the prefix")
endif()
install(TARGETS ppfc_python LIBRARY DESTINATION ${PPFC_PYTHON_INSTALL_DIR}/ppfc)
install(FILES ppfc/__init__.py DESTINATION ${PPFC_PYTHON_INSTALL_DIR}/ppfc)
