# Benchmarks: not part of the test suite (`make bench` runs bench/run-slugsin.sh).
add_executable(mnemo-bench mnemo_bench.cpp)
target_link_libraries(mnemo-bench PRIVATE mnemo_synth mnemo_io)
# The studio's figures: compile latency, live-run updates a second and the server's CPU share.
add_executable(mnemo-studio-bench studio_timing.cpp)
target_link_libraries(mnemo-studio-bench PRIVATE mnemo_studio mnemo_beast_http_client nlohmann_json::nlohmann_json)
