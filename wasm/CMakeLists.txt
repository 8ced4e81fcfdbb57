# Native build of the geometry core: the shared library the training pipeline loads through
# ctypes, the GoogleTest suite, and (with RIGNET_FUZZ, clang) the libFuzzer targets.
# The WebAssembly build of the same sources is scripts/build-wasm (em++ directly, reproducible).
cmake_minimum_required(VERSION 3.18)
project(rignet_core CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RIGNET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIGNET_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RIGNET_TESTS "Build the GoogleTest suite" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB RIGNET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(SORT RIGNET_SOURCES)

if(RIGNET_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from inside the library
endif()
if(RIGNET_SANITIZE OR RIGNET_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(rignet_core_objects OBJECT ${RIGNET_SOURCES})
target_include_directories(rignet_core_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rignet_core_objects PUBLIC Eigen3::Eigen)
target_compile_options(rignet_core_objects PRIVATE -Wall -Wextra -Wno-unused-parameter)

add_library(rignet_core SHARED $<TARGET_OBJECTS:rignet_core_objects>)
target_link_libraries(rignet_core PUBLIC Eigen3::Eigen)
add_library(rignet_core_static STATIC $<TARGET_OBJECTS:rignet_core_objects>)
target_include_directories(rignet_core_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rignet_core_static PUBLIC Eigen3::Eigen)

# A small CLI over the same library: `rignet_core_bench` times each step natively.
file(GLOB RIGNET_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
foreach(tool ${RIGNET_TOOLS})
  get_filename_component(name ${tool} NAME_WE)
  add_executable(${name} ${tool})
  target_link_libraries(${name} rignet_core_static)
endforeach()

if(RIGNET_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB RIGNET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(rignet_core_tests ${RIGNET_TEST_SOURCES})
  target_include_directories(rignet_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(rignet_core_tests rignet_core_static GTest::gtest GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(rignet_core_tests)
endif()

if(RIGNET_FUZZ)
  file(GLOB RIGNET_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzzer.cpp)
  foreach(fuzzer ${RIGNET_FUZZERS})
    get_filename_component(name ${fuzzer} NAME_WE)
    add_executable(${name} ${fuzzer})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} rignet_core_static)
  endforeach()
endif()
