# The Python module under ctest: pytest over tests/python (the API, its errors, a run against
# ppfc-sim's, run folders, the controller against examples/drive_controller), then the examples
# of examples/python and the notebook, each run as a user runs it.
set(python_env
  PYTHONPATH=${CMAKE_BINARY_DIR}/python
  PPFC_SIM=$<TARGET_FILE:ppfc-sim>
  PPFC_DRIVE_CONTROLLER=$<TARGET_FILE:drive_controller_reference>
  PPFC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  PPFC_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}
  PYTHONDONTWRITEBYTECODE=1)

# examples/drive_controller (C++) built in the tree: the reference of the Python port
add_executable(drive_controller_reference ${PROJECT_SOURCE_DIR}/examples/drive_controller/main.cpp)
target_link_libraries(drive_controller_reference PRIVATE ppfc::controller ppfc_warnings)

execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(WARNING "python3-pytest is missing: the Python tests are not registered (scripts/setup.sh)")
  return()
endif()

# one ctest entry per test file, so that -j2 runs them side by side
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900)
endforeach()

# the examples and the notebook, as a user runs them
add_test(NAME python_example_drive_controller
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/drive_controller.py
                 ${PROJECT_SOURCE_DIR}/assets/panda/panda_printhead.urdf)
add_test(NAME python_example_calibration_study
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/calibration_study.py
                 --trials 4 --out ${CMAKE_CURRENT_BINARY_DIR}/calibration_study)
add_test(NAME python_example_calibration_limit
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/calibration_limit.py
                 --trials 3 --area 16 --min-trials 2 --restart
                 --out ${CMAKE_CURRENT_BINARY_DIR}/calibration_limit)
add_test(NAME python_notebook
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.sh ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/examples/python/testbed.ipynb
                 ${CMAKE_CURRENT_BINARY_DIR}/notebook)
set_tests_properties(python_example_drive_controller python_example_calibration_study
                     python_example_calibration_limit python_notebook PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900)
