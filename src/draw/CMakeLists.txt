mnemo_library(mnemo_draw
  SOURCES svg.cpp events.cpp map_svg.cpp timeline_svg.cpp outputs.cpp
  DEPS mnemo_sim fmt::fmt)
