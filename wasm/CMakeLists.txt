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
target_compile_options(rignet_core_objects PRIVATE -Wall -Wextra -Wno-unused-parameter)

add_library(rignet_core SHARED $<TARGET_OBJECTS:rignet_core_objects>)
add_library(rignet_core_static STATIC $<TARGET_OBJECTS:rignet_core_objects>)
target_include_directories(rignet_core_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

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

  # Native vs WebAssembly: the digest tool (tools/rignet_core_digest.cpp, every function of the
  # header on fixed cases) built with em++ too, with the flags of scripts/build-wasm, for Node;
  # WasmDigestMatchesNative fails on any line the two builds print differently. Objects one per
  # source, so a change rebuilds only its own. Without em++ or node: skipped, saying why (CI: failed).
  find_program(RIGNET_EMXX em++)
  find_program(RIGNET_NODE node)
  if(RIGNET_EMXX AND RIGNET_NODE AND NOT RIGNET_SANITIZE AND NOT RIGNET_FUZZ)
    set(dw ${CMAKE_CURRENT_BINARY_DIR}/digest-wasm)
    file(MAKE_DIRECTORY ${dw})
    file(WRITE ${dw}/package.json "{ \"type\": \"commonjs\" }\n")  # not the repo's ES modules
    set(node_path "$ENV{NODE_PATH}")
    if(NOT node_path)
      set(node_path /usr/share/nodejs)  # Debian's em++ needs it (acorn)
    endif()
    set(emxx ${CMAKE_COMMAND} -E env NODE_PATH=${node_path} ${RIGNET_EMXX})
    set(em_flags -std=c++17 -O3 -msimd128 -fwasm-exceptions -DNDEBUG)
    set(em_includes -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${CMAKE_CURRENT_SOURCE_DIR}/src)
    file(GLOB RIGNET_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h
         ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h ${CMAKE_CURRENT_SOURCE_DIR}/tests/fixtures.h)
    set(em_objects)
    foreach(source ${RIGNET_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tools/rignet_core_digest.cpp)
      get_filename_component(name ${source} NAME_WE)
      add_custom_command(OUTPUT ${dw}/${name}.o
                         COMMAND ${emxx} ${em_flags} ${em_includes} -c ${source} -o ${dw}/${name}.o
                         DEPENDS ${source} ${RIGNET_HEADERS} VERBATIM)
      list(APPEND em_objects ${dw}/${name}.o)
    endforeach()
    add_custom_command(OUTPUT ${dw}/rignet_core_digest.js
                       COMMAND ${emxx} ${em_flags} -sENVIRONMENT=node -sSINGLE_FILE=1
                               -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB -sINITIAL_MEMORY=32MB
                               -sTOTAL_STACK=1MB ${em_objects} -o ${dw}/rignet_core_digest.js
                       DEPENDS ${em_objects} VERBATIM)
    add_custom_target(rignet_core_digest_wasm ALL DEPENDS ${dw}/rignet_core_digest.js)
    add_test(NAME WasmDigestMatchesNative
             COMMAND ${CMAKE_COMMAND} -DNATIVE=$<TARGET_FILE:rignet_core_digest> -DNODE=${RIGNET_NODE}
                     -DWASM=${dw}/rignet_core_digest.js
                     -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/include/rignet_core.h
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_digest.cmake)
  else()
    message(STATUS "WasmDigestMatchesNative will be skipped: em++ or node not found")
    add_test(NAME WasmDigestMatchesNative
             COMMAND sh -c "echo 'WasmDigestMatchesNative: em++ or node not found (scripts/setup installs emscripten)'; case \"$CI\" in true|1) echo 'CI=true: a failure, not a skip'; exit 1;; esac; exit 77")
    set_tests_properties(WasmDigestMatchesNative PROPERTIES SKIP_RETURN_CODE 77)
  endif()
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
