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
# A static library's objects need not wait for the libraries it links to be archived: the
# layer libraries below compile in parallel as the one engine library did.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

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

# Include paths are rooted at the top of the tree ("engine/statics/statics.h", "render/png.h"),
# yet no library sees the whole tree: each one's include root is a view in the build tree that
# holds links to its own headers only, so an include that runs against the layers
# (compile <- model <- statics <- physics; io; render; planner) names no file and fails to
# compile. Only the folder's own headers are linked, not its subfolders: engine/physics/private
# is a view of its own, seen by the physics sources alone. The glob makes a new header visible
# at the next build.
function(liftplan_include_view target scope folder)
  if(scope STREQUAL "PRIVATE")
    set(view ${PROJECT_BINARY_DIR}/include_views/${target}.private)
  else()
    set(view ${PROJECT_BINARY_DIR}/include_views/${target})
  endif()
  file(REMOVE_RECURSE ${view}/${folder})
  file(MAKE_DIRECTORY ${view}/${folder})
  file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/${folder}
       ${PROJECT_SOURCE_DIR}/${folder}/*.h)
  foreach(header ${headers})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${header} ${view}/${folder}/${header}
         SYMBOLIC)
  endforeach()
  target_include_directories(${target} ${scope} ${view})
endfunction()

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(planner)

add_executable(liftplan planner/cli/main.cpp)
target_link_libraries(liftplan PRIVATE liftplan_planner liftplan_options)

# The engine and the io library link no GL, OSMesa, assimp or image code: configuring
# fails if one of them reaches such a target through any of its link dependencies (PRIVATE
# ones included). tests/link/ checks the same on a linked program.
set(LIFTPLAN_GL_TARGETS liftplan_render liftplan_glad PkgConfig::OSMESA PkgConfig::STB
    assimp::assimp OpenGL::GL OpenGL::OpenGL OpenGL::EGL OpenGL::GLX OpenGL::OSMesa)
function(liftplan_assert_no_gl target)
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending t)
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(type ${t} TYPE)
    set(deps "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(link ${t} LINK_LIBRARIES)
      if(link)
        list(APPEND deps ${link})
      endif()
    endif()
    get_target_property(interface ${t} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND deps ${interface})
    endif()
    foreach(dep ${deps})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep IN_LIST LIFTPLAN_GL_TARGETS)
        message(FATAL_ERROR "${target} links ${dep} (through ${t}); the engine and the io "
                            "library must build without GL, OSMesa or assimp")
      endif()
      list(APPEND pending ${dep})
    endforeach()
  endwhile()
endfunction()
foreach(target liftplan_compile liftplan_model liftplan_statics liftplan_physics liftplan_engine
               liftplan_io)
  liftplan_assert_no_gl(${target})
endforeach()

if(LIFTPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIFTPLAN_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()
