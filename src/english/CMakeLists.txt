# The compiler from structured English (LTLMoP's grammar and the paper's grammar with implicit memory)
# to GR(1): lexer/parser (layer 1), meaning with memory propositions (layer 2), pipeline (layer 3).
mnemo_library(mnemo_english
  SOURCES lexer.cpp ast.cpp sentence_forms.cpp parser.cpp vocabulary.cpp memory.cpp meaning.cpp table1.cpp mission_parser.cpp mission_patterns.cpp compile.cpp explain.cpp regions.cpp decomposed_files.cpp ltl_spec.cpp option_warnings.cpp fast_slow.cpp
  DEPS mnemo_decompose mnemo_ltlmop mnemo_gr1 mnemo_formula mnemo_diag)
