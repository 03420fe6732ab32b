find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/test_*.cpp goes into one test binary; each TEST is its own ctest entry.
file(GLOB DSEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(dsem_tests ${DSEM_TEST_SOURCES})
target_link_libraries(dsem_tests PRIVATE dsem_cli GTest::gtest GTest::gtest_main)
target_compile_definitions(dsem_tests PRIVATE DSEM_BINARY="$<TARGET_FILE:dsem>" DSEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(dsem_tests dsem)
gtest_discover_tests(dsem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
