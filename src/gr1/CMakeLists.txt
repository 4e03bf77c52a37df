mnemo_library(mnemo_gr1 SOURCES spec.cpp DEPS mnemo_formula mnemo_diag)
