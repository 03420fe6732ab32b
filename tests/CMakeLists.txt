find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/test_*.cpp goes into one test binary; each TEST is its own ctest entry.
file(GLOB DSEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(dsem_tests ${DSEM_TEST_SOURCES})
target_link_libraries(dsem_tests PRIVATE dsem_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(dsem_tests PRIVATE DSEM_BINARY="$<TARGET_FILE:dsem>" DSEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(dsem_tests dsem)
gtest_discover_tests(dsem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# Under CMAKE_UNITY_BUILD (the sanitizer tree of .ci/run) these files define
# helpers of the same names as others in their anonymous namespaces, so each
# builds on its own.
set_source_files_properties(
  test_pi_groups.cpp test_platens.cpp test_rock_bond_law.cpp test_scene_file_errors.cpp test_vtk_recorder.cpp
  test_ucs_specimen.cpp test_shape_mass.cpp test_specimen.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
