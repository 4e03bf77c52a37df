# Benchmarks: not part of the test suite (`make bench` runs bench/run-slugsin.sh).
add_executable(mnemo-bench mnemo_bench.cpp)
target_link_libraries(mnemo-bench PRIVATE mnemo_synth mnemo_io)
