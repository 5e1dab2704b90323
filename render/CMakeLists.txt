# render: everything that presents state to people (text formatting, JSON, and later the
# OSMesa snapshots and reports). It reads state and never changes it.
add_library(liftplan_render STATIC
  format.cpp
  json_writer.cpp
)
target_include_directories(liftplan_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftplan_render PUBLIC liftplan_engine PRIVATE liftplan_options)
