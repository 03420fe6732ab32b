# The Python module `dsem` (pybind11): the compiled part `_dsem` and the
# package around it, laid out in the build tree as an importable package
# (build/python/dsem/), so that PYTHONPATH=build/python imports it.
find_package(pybind11 2.6 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation of the module (minutes of serial LTO
# over the whole library for no measured gain in a module that only drives it).
pybind11_add_module(_dsem MODULE NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/DsemModule.cpp)
target_link_libraries(_dsem PRIVATE dsem_cli)
set_target_properties(_dsem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/dsem)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/dsem/__init__.py ${CMAKE_BINARY_DIR}/python/dsem/__init__.py COPYONLY)

if(DSEM_BUILD_TESTS)
  # The pytest suite, under the interpreter the module was built for.
  add_test(NAME python.dsem
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python.dsem PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DSEM_BINARY=$<TARGET_FILE:dsem>;DSEM_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
