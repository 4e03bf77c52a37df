# `mnemo check`: findings about tasks that may be realizable and still wrong (issue 19).
# One source file per check.
mnemo_library(mnemo_checks
  SOURCES checks.cpp
    game_support.cpp well_separation.cpp vacuity.cpp stay_blocks_goal.cpp
  DEPS mnemo_analysis)
