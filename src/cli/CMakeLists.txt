# One file per subcommand (cmd_<name>.cpp, registered in main.cpp), so faces grow independently.
add_executable(mnemo main.cpp)
target_link_libraries(mnemo PRIVATE mnemo_io CLI11::CLI11 fmt::fmt)
