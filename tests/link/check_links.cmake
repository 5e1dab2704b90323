# cmake -DPROGRAM=FILE -DEXPECT=absent|present -P check_links.cmake
# Lists the shared libraries PROGRAM loads (ldd: direct and indirect) and fails when one of GL,
# OSMesa, glapi or assimp is there (EXPECT=absent) or when none is (EXPECT=present, the check
# of the check on a program that renders).
if(NOT PROGRAM OR NOT EXPECT MATCHES "^(absent|present)$")
  message(FATAL_ERROR "usage: cmake -DPROGRAM=FILE -DEXPECT=absent|present -P check_links.cmake")
endif()
execute_process(COMMAND ldd ${PROGRAM} OUTPUT_VARIABLE libraries RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${PROGRAM} failed (${rc})")
endif()
string(REGEX MATCHALL "lib(OSMesa|GL|GLX|GLdispatch|EGL|OpenGL|glapi|assimp)[^ \t\n]*\\.so[^ \t\n]*"
       found "${libraries}")
list(REMOVE_DUPLICATES found)
if(EXPECT STREQUAL "absent" AND found)
  message(FATAL_ERROR "${PROGRAM} loads ${found}: the engine and the io library must not")
endif()
if(EXPECT STREQUAL "present" AND NOT found)
  message(FATAL_ERROR "${PROGRAM} loads no GL, OSMesa or assimp library; ldd said:\n${libraries}")
endif()
list(LENGTH found n)
message(STATUS "${PROGRAM}: ${n} GL, OSMesa or assimp libraries (${found})")
