# grammar: PDDL text to a checked AST (Boost Spirit X3), errors with locations, a printer.
lookahead_add_library(lookahead_grammar SOURCES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src
  PRIVATE_LINKS Boost::headers lookahead_support)
