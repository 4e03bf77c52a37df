# `mnemo check`: findings about tasks that may be realizable and still wrong (issue 19).
# One source file per check.
mnemo_library(mnemo_checks
  SOURCES checks.cpp
    game_support.cpp well_separation.cpp vacuity.cpp stay_blocks_goal.cpp
    support.cpp unreachable_region.cpp unused_proposition.cpp memory_never_set.cpp trivial_controller.cpp
    losing_initial_states.cpp pulse_lost_in_motion.cpp finding_json.cpp
  DEPS mnemo_analysis fmt::fmt)
# GCC 12 under ASan/UBSan sees a false 'maybe uninitialized' inside std::regex's std::function
# (libstdc++'s own code; test_docs has the same note); the Release build has no such warning.
set_source_files_properties(pulse_lost_in_motion.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
