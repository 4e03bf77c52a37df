# `mnemo check`: findings about tasks that may be realizable and still wrong (issue 19).
# One source file per check.
mnemo_library(mnemo_checks
  SOURCES checks.cpp
  DEPS mnemo_analysis)
