# One file per subcommand (cmd_<name>.cpp, registered in main.cpp), so faces grow independently.
add_executable(mnemo main.cpp load_spec.cpp outputs.cpp cmd_compile.cpp cmd_synth.cpp cmd_verify.cpp cmd_explain.cpp
  cmd_simulate.cpp)
target_link_libraries(mnemo PRIVATE mnemo_io mnemo_synth mnemo_explicit mnemo_english
  mnemo_analysis mnemo_repair mnemo_exec_task mnemo_sim mnemo_draw CLI11::CLI11 fmt::fmt)
target_compile_definitions(mnemo PRIVATE MNEMO_VERSION="${PROJECT_VERSION}")
# The executable lands at the top of the build directory: `make run` calls build/mnemo.
set_target_properties(mnemo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# `mnemo studio` (src/studio/): the page's built files are looked for in <build>/studio-web unless --web.
target_sources(mnemo PRIVATE cmd_studio.cpp cmd_studio_child.cpp)
target_link_libraries(mnemo PRIVATE mnemo_studio)
target_compile_definitions(mnemo PRIVATE MNEMO_STUDIO_WEB_DIR="${CMAKE_BINARY_DIR}/studio-web")
# `mnemo run` (cmd_run.cpp): a task on a robot through the robot bridge (src/robot/).
target_sources(mnemo PRIVATE cmd_run.cpp)
target_link_libraries(mnemo PRIVATE mnemo_robot)
# `mnemo execute` (cmd_execute.cpp) and the controllers every run command loads or makes (controllers.cpp).
target_sources(mnemo PRIVATE cmd_execute.cpp controllers.cpp)
# `mnemo check` (cmd_check.cpp): what may be wrong with a realizable task (src/analysis/checks/).
target_sources(mnemo PRIVATE cmd_check.cpp)
target_link_libraries(mnemo PRIVATE mnemo_checks)
# `mnemo play` (cmd_play.cpp): the task played in the terminal (src/analysis/play_session.hpp).
target_sources(mnemo PRIVATE cmd_play.cpp)
target_link_libraries(mnemo PRIVATE mnemo_play)
