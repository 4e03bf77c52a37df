cmake_minimum_required(VERSION 3.25)
project(mnemo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MNEMO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# OFF (`make run`): only the `mnemo` binary, its libraries and the page; no GoogleTest nor Benchmark needed.
option(MNEMO_TESTS "Build the tests and the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Werror)
if(MNEMO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
if(MNEMO_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
find_package(Boost REQUIRED)
find_path(BUDDY_INCLUDE_DIR bdd.h REQUIRED)
find_library(BUDDY_LIBRARY bdd REQUIRED)
add_library(buddy::bdd UNKNOWN IMPORTED)
set_target_properties(buddy::bdd PROPERTIES
  IMPORTED_LOCATION "${BUDDY_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${BUDDY_INCLUDE_DIR}")

# Code that reads HTTP responses with Beast (the studio's test client and bench) links this: GCC 12
# with the sanitizers' instrumentation sees a boost::optional "maybe used uninitialized" in Boost 1.74
# Beast's response parser (basic_parser.hpp:66), a false positive that -Werror would make a failed build.
add_library(mnemo_beast_http_client INTERFACE)
target_link_libraries(mnemo_beast_http_client INTERFACE Boost::headers)
target_compile_options(mnemo_beast_http_client INTERFACE -Wno-maybe-uninitialized)

# Read-only data beside the repository (tests that use it skip where it is absent).
set(MNEMO_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ data folder")

enable_testing()
add_subdirectory(src)
# The sanitizer build only reruns the C++ tests: the page (npm, Vite, into
# ${CMAKE_BINARY_DIR}/studio-web) and the benchmarks are the Release build's, which keeps CI short.
if(NOT MNEMO_SANITIZE)
  add_subdirectory(web)
endif()
if(MNEMO_TESTS)
  add_subdirectory(tests)
  if(NOT MNEMO_SANITIZE)
    add_subdirectory(bench)
  endif()
endif()
