mnemo_library(mnemo_formula SOURCES formula.cpp substitution.cpp)
