cmake_minimum_required(VERSION 3.25)
project(tarmac VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

find_package(Torch REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Environments: no LibTorch, only the standard library.
file(GLOB TARMAC_ENV_SOURCES CONFIGURE_DEPENDS src/tarmac/envs/*.cpp src/tarmac/util/*.cpp)
# Everything else: models, training, evaluation, visualisation.
file(GLOB TARMAC_NN_SOURCES CONFIGURE_DEPENDS
  src/tarmac/models/*.cpp src/tarmac/train/*.cpp src/tarmac/eval/*.cpp src/tarmac/viz/*.cpp
  src/tarmac/bench/*.cpp)

add_library(tarmac STATIC ${TARMAC_ENV_SOURCES} ${TARMAC_NN_SOURCES})
target_include_directories(tarmac PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(tarmac PRIVATE -Wall -Wextra -Wno-unused-parameter
                       -Wno-missing-field-initializers)
target_link_libraries(tarmac PUBLIC torch yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
                      PNG::PNG GIF::GIF Threads::Threads ${CMAKE_DL_LIBS})

file(GLOB TARMAC_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(tarmac_cli ${TARMAC_CLI_SOURCES})
set_target_properties(tarmac_cli PROPERTIES OUTPUT_NAME tarmac)
target_link_libraries(tarmac_cli PRIVATE tarmac CLI11::CLI11 benchmark::benchmark)

enable_testing()
file(GLOB TARMAC_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp)
add_executable(tarmac_tests ${TARMAC_TEST_SOURCES})
target_link_libraries(tarmac_tests PRIVATE tarmac GTest::gtest GTest::gtest_main)
target_compile_definitions(tarmac_tests PRIVATE
  TARMAC_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  TARMAC_CLI_PATH="$<TARGET_FILE:tarmac_cli>")
add_dependencies(tarmac_tests tarmac_cli)
include(GoogleTest)
gtest_discover_tests(tarmac_tests DISCOVERY_TIMEOUT 120)

# The analysis scripts are tested on hand-built replays (tests/scripts/).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB TARMAC_SCRIPT_TESTS CONFIGURE_DEPENDS tests/scripts/*_test.py)
foreach(script_test ${TARMAC_SCRIPT_TESTS})
  get_filename_component(script_test_name ${script_test} NAME_WE)
  add_test(NAME scripts.${script_test_name} COMMAND ${Python3_EXECUTABLE} ${script_test})
endforeach()

file(GLOB TARMAC_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(TARMAC_BENCH_SOURCES)
  add_executable(tarmac_microbench ${TARMAC_BENCH_SOURCES})
  target_link_libraries(tarmac_microbench PRIVATE tarmac benchmark::benchmark)
endif()
