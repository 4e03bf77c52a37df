# Benchmarks: not part of the test suite (`make bench` runs bench/run-slugsin.sh).
add_executable(mnemo-bench mnemo_bench.cpp)
target_link_libraries(mnemo-bench PRIVATE mnemo_synth mnemo_io)
# The studio's figures: compile latency, live-run updates a second and the server's CPU share.
add_executable(mnemo-studio-bench studio_timing.cpp)
target_link_libraries(mnemo-studio-bench PRIVATE mnemo_studio mnemo_beast_http_client nlohmann_json::nlohmann_json)
target_include_directories(mnemo-studio-bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio)  # http_exchange.hpp
# Issue #28: N live runs x M clients on one studio: updates a second, late ones, the runs' pace.
add_executable(mnemo-studio-load studio_load.cpp)
target_link_libraries(mnemo-studio-load PRIVATE mnemo_beast_http_client nlohmann_json::nlohmann_json)
target_include_directories(mnemo-studio-load PRIVATE ${CMAKE_SOURCE_DIR}/tests/studio)
# Issue #21: each mission pattern on examples/missions/wards.regions: memories, BDD sizes, synthesis time.
add_executable(mnemo-mission-bench mission_patterns.cpp)
target_link_libraries(mnemo-mission-bench PRIVATE mnemo_english mnemo_synth benchmark::benchmark)
target_include_directories(mnemo-mission-bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(mnemo-mission-bench PRIVATE MNEMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Issue #31: `mnemo explain --fix` on the corpus and the examples, and with each assumption deleted.
add_executable(mnemo-repair-bench repair_bench.cpp)
target_link_libraries(mnemo-repair-bench PRIVATE mnemo_repair fmt::fmt)
target_include_directories(mnemo-repair-bench PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests/analysis)
target_compile_definitions(mnemo-repair-bench PRIVATE MNEMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MNEMO_SHARED_DIR="${MNEMO_SHARED_DIR}")
# Issue #27: goals an hour and standing still while a goal could be forced, standard against eager.
add_executable(mnemo-strategy-bench strategies.cpp)
target_link_libraries(mnemo-strategy-bench PRIVATE mnemo_english mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth mnemo_draw)
target_include_directories(mnemo-strategy-bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(mnemo-strategy-bench PRIVATE MNEMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
