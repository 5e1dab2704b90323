cmake_minimum_required(VERSION 3.25)
project(liftplan VERSION 0.1.0 LANGUAGES CXX)

option(LIFTPLAN_WERROR "Treat compiler warnings as errors" ON)
option(LIFTPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIFTPLAN_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(LIFTPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings and determinism flags for our own targets only (dependencies are system packages).
add_library(liftplan_options INTERFACE)
target_compile_options(liftplan_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(LIFTPLAN_WERROR)
  target_compile_options(liftplan_options INTERFACE -Werror)
endif()
if(LIFTPLAN_SANITIZE)
  # -O1 as the sanitizers' own documentation advises: Eigen at -O0 is tens of times slower, and
  # the statics and time-domain suites would take most of CI's time.
  # GCC 12 at -O1 with the sanitizers warns falsely that libstdc++'s own <regex> states "may be
  # used uninitialized"; that one warning is off in this build only (Release keeps it).
  target_compile_options(liftplan_options INTERFACE
    -O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    -Wno-maybe-uninitialized)
  target_link_options(liftplan_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(planner)

add_executable(liftplan planner/main.cpp)
target_link_libraries(liftplan PRIVATE liftplan_planner liftplan_options)

if(LIFTPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIFTPLAN_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
