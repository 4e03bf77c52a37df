add_executable(mnemo main.cpp)
target_link_libraries(mnemo PRIVATE mnemo_io CLI11::CLI11 fmt::fmt)
