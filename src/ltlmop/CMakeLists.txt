mnemo_library(mnemo_ltlmop
  SOURCES lines.cpp spec_file.cpp region_map.cpp region_map_writer.cpp shared_edges.cpp region_polygon.cpp region_encoding.cpp move_lengths.cpp jtlv_writer.cpp jtlv_reader.cpp ltl_syntax.cpp
  DEPS mnemo_gr1 mnemo_io nlohmann_json::nlohmann_json Boost::headers)
# Boost 1.74's Geometry includes a deprecated header of its own; its pragma message is noise.
target_compile_definitions(mnemo_ltlmop PUBLIC BOOST_ALLOW_DEPRECATED_HEADERS)
