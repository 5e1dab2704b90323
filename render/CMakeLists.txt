# render: the OSMesa snapshots of a scene's state. It reads state and never changes it. Its
# headers see the engine's model and statics and the io library (text formats), not physics.
add_library(liftplan_render STATIC
  camera.cpp
  mesh.cpp
  osmesa_context.cpp
  png.cpp
  text.cpp
  # The renderer and its passes (render/private/renderer_impl.h).
  renderer.cpp
  render_state.cpp
  scene_pass.cpp
  draw_pass.cpp
  label_pass.cpp
  gl_objects.cpp
)
liftplan_include_view(liftplan_render PUBLIC render)
liftplan_include_view(liftplan_render PRIVATE render/private)
target_link_libraries(liftplan_render PUBLIC liftplan_statics liftplan_io PRIVATE liftplan_options)

# OpenGL 3.3 core functions through one glad loader, generated at build time by Debian's
# python3-glad (2.x CLI) and fed by OSMesaGetProcAddress. glvnd libGL is never linked: OSMesa is
# the GL implementation. The interpreter must be the one that sees python3-glad (a python3 from
# pyenv or a venv earlier on PATH does not), so the candidates are tried in order.
set(LIFTPLAN_GLAD_PYTHON "" CACHE FILEPATH "Python 3 interpreter that can import glad")
if(NOT LIFTPLAN_GLAD_PYTHON)
  find_program(_liftplan_path_python3 python3)
  foreach(candidate /usr/bin/python3 ${_liftplan_path_python3})
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import glad"
                      RESULT_VARIABLE _glad_rc OUTPUT_QUIET ERROR_QUIET)
      if(_glad_rc EQUAL 0)
        set(LIFTPLAN_GLAD_PYTHON "${candidate}" CACHE FILEPATH
            "Python 3 interpreter that can import glad" FORCE)
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT LIFTPLAN_GLAD_PYTHON)
  message(FATAL_ERROR "no python3 that can 'import glad' (Debian package python3-glad; .ci/setup)")
endif()

set(LIFTPLAN_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${LIFTPLAN_GLAD_DIR}/include/glad/gl.h ${LIFTPLAN_GLAD_DIR}/src/gl.c
  COMMAND ${LIFTPLAN_GLAD_PYTHON} -m glad --api gl:core=3.3 --extensions= --reproducible --quiet
          --out-path ${LIFTPLAN_GLAD_DIR} c
  COMMENT "Generating the OpenGL 3.3 core loader (glad)"
  VERBATIM)
# The generated loader is C that also compiles as C++; the project enables only CXX.
set_source_files_properties(${LIFTPLAN_GLAD_DIR}/src/gl.c PROPERTIES LANGUAGE CXX
                            GENERATED TRUE)
add_library(liftplan_glad STATIC ${LIFTPLAN_GLAD_DIR}/src/gl.c)
set_target_properties(liftplan_glad PROPERTIES LINKER_LANGUAGE CXX POSITION_INDEPENDENT_CODE ON)
target_include_directories(liftplan_glad SYSTEM PUBLIC ${LIFTPLAN_GLAD_DIR}/include)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(assimp REQUIRED)
# PNG encoding (png.cpp): zlib's deflate and CRC (Debian zlib1g-dev).
find_package(ZLIB REQUIRED)
target_link_libraries(liftplan_render PRIVATE liftplan_glad PkgConfig::OSMESA PkgConfig::STB
                      assimp::assimp ZLIB::ZLIB)
