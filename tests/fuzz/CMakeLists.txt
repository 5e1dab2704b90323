# liftplan_fuzz: the mutation fuzzer over the scene reader, the compiler and --set. Plain C++
# (no libFuzzer), so that the g++ sanitizer build runs it: longer runs with --seconds S.
find_package(Threads REQUIRED)
add_executable(liftplan_fuzz scene_fuzz.cpp)
target_link_libraries(liftplan_fuzz PRIVATE liftplan_planner liftplan_engine Threads::Threads
                      liftplan_options)
target_compile_definitions(liftplan_fuzz PRIVATE LIFTPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A short run in every test suite; a finding fails the test and leaves its input in the folder.
add_test(NAME fuzz.scene_reader
         COMMAND liftplan_fuzz --seed 1 --cases 300 --out ${CMAKE_CURRENT_BINARY_DIR}/findings
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
