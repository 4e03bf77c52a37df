mnemo_library(mnemo_diag SOURCES diagnostic.cpp)
