# The studio's server (issue #16): a face beside src/cli/, HTTP and WebSocket on Boost.Beast
# (header-only in Boost 1.74), over the same library calls the commands make.
find_package(Threads REQUIRED)
mnemo_library(mnemo_studio
  SOURCES api_error.cpp task_folder.cpp compile_view.cpp static_files.cpp child_process.cpp child_main.cpp child_job.cpp synthesis_job.cpp
          job_table.cpp symbolic_child.cpp request_guard.cpp live_run.cpp live_run_robot.cpp run_table.cpp studio.cpp server.cpp
  DEPS mnemo_english mnemo_analysis mnemo_repair mnemo_synth mnemo_exec_task mnemo_sim mnemo_robot mnemo_draw
       Boost::headers Threads::Threads nlohmann_json::nlohmann_json fmt::fmt)
