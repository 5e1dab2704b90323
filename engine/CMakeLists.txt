# engine: the scene compiler (document -> SceneModel) and, later, the physics. Bullet stays
# PRIVATE to this target: nothing above it sees a bt* type.
add_library(liftplan_engine STATIC
  compile/compiler.cpp
  compile/diagnostics.cpp
  compile/document.cpp
  compile/scene_model.cpp
  compile/units.cpp
)
target_include_directories(liftplan_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liftplan_engine
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp liftplan_options)
