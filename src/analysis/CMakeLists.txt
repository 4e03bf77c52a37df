# Why a specification cannot be synthesized: classification, core, counterstrategy (issue 5).
mnemo_library(mnemo_analysis
  SOURCES problem.cpp sentence_game.cpp game_checks.cpp classify.cpp core.cpp counterstrategy.cpp
          counterstrategy_check.cpp best_play.cpp play_check.cpp play.cpp explain.cpp
  DEPS mnemo_english mnemo_synth mnemo_io mnemo_gr1 nlohmann_json::nlohmann_json)
add_subdirectory(checks)
# `mnemo play` (issue 19): the task played in the terminal, against the controller (exec's monitor
# names broken assumptions) or against the counterstrategy.
mnemo_library(mnemo_play
  SOURCES play_session.cpp environment_game.cpp robot_game.cpp
  DEPS mnemo_analysis mnemo_exec)
# `mnemo explain --fix` (issue 31): assumptions mined from the counterstrategy, said in the task's
# own language and checked (realizable, well separated, each needed) on the repaired text.
mnemo_library(mnemo_repair
  SOURCES assumption_mining.cpp repair_sentences.cpp repair.cpp
  DEPS mnemo_checks mnemo_analysis nlohmann_json::nlohmann_json)
