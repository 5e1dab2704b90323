# The engine and the io library link no GL, OSMesa or assimp (configuring checks their link
# interfaces; these tests check a program that links only them, and, so that the check is seen
# to find what it looks for, the liftplan command, which renders).
add_executable(liftplan_engine_only engine_only.cpp)
target_link_libraries(liftplan_engine_only PRIVATE liftplan_engine liftplan_io liftplan_options)

add_test(NAME link.engine_only_runs
         COMMAND liftplan_engine_only scenes/e4_simple_crane.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(link.engine_only_runs PROPERTIES
                     PASS_REGULAR_EXPRESSION "^\\{\"converged\":true,.*\"steps\":10,\"chart\":true\\}")
add_test(NAME link.engine_loads_no_gl
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:liftplan_engine_only> -DEXPECT=absent
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
add_test(NAME link.liftplan_loads_gl
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:liftplan> -DEXPECT=present
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)

# The layers' and the planner rooms' include views refuse an include that runs against them:
# each probe below is a source that must not compile, built on demand by its test, which passes
# on the compiler's own "No such file" for the header that the probe's library may not see.
foreach(probe model_includes_physics:liftplan_model:engine/physics/scene_world.h
              planner_includes_bullet_rows:liftplan_planner:engine/physics/private/rope_constraint.h
              checks_includes_run:liftplan_planner_checks:planner/run/static_plan.h
              run_includes_output:liftplan_planner_run:planner/output/results.h
              output_includes_report:liftplan_planner_output:planner/report/report.h
              operability_includes_report:liftplan_planner_operability:planner/report/report.h
              gui_includes_cli:liftplan_planner_gui:planner/cli/cli.h)
  string(REPLACE ":" ";" probe ${probe})
  list(GET probe 0 name)
  list(GET probe 1 library)
  list(GET probe 2 header)
  add_library(liftplan_probe_${name} OBJECT EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(liftplan_probe_${name} PRIVATE ${library} liftplan_options)
  add_test(NAME link.refuses_${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target liftplan_probe_${name})
  string(REPLACE "." "\\." header_regex ${header})
  set_tests_properties(link.refuses_${name} PROPERTIES
                       PASS_REGULAR_EXPRESSION "${header_regex}: No such file or directory")
endforeach()
