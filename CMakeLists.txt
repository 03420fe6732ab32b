cmake_minimum_required(VERSION 3.20)
project(dsem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG")

option(DSEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DSEM_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization iostreams)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_compile_options(-Wall -Wextra -Wpedantic)

# Everything but main(): the data (scene/), the verbs (engines/) and files (io/).
file(GLOB DSEM_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_SOURCE_DIR}/engines/*.cpp
  ${CMAKE_SOURCE_DIR}/io/*.cpp)
add_library(dsem_core STATIC ${DSEM_CORE_SOURCES})
target_include_directories(dsem_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(dsem_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX Boost::serialization Boost::iostreams
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML PRIVATE CGAL::CGAL)
# CGAL's own headers are not warning-clean under -Wpedantic; they are system headers here.
target_compile_options(dsem_core PRIVATE -frounding-math)

# The command line's pieces (subcommands, parsing) are a library so tests can reach them.
file(GLOB DSEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
list(REMOVE_ITEM DSEM_APP_SOURCES ${CMAKE_SOURCE_DIR}/apps/main.cpp)
add_library(dsem_cli STATIC ${DSEM_APP_SOURCES})
target_link_libraries(dsem_cli PUBLIC dsem_core)
add_executable(dsem ${CMAKE_SOURCE_DIR}/apps/main.cpp)
target_link_libraries(dsem PRIVATE dsem_cli)

if(DSEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DSEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
