# Map decomposition (issue #6): overlapping regions and locatives cut into pieces, with Boost.Geometry.
mnemo_library(mnemo_decompose
  SOURCES geometry.cpp locative.cpp piece_check.cpp decomposition.cpp mapping_text.cpp convex_pieces.cpp
  DEPS mnemo_ltlmop mnemo_diag Boost::headers fmt::fmt)
# Boost 1.74's Geometry includes a deprecated header of its own; its pragma message is noise.
# NO_ROBUSTNESS: Boost 1.74 rescales coordinates to integers inside every boolean operation, which
# moves even the input's own vertices by ~1e-6, so areas no longer add up and pieces touching
# nearly at a point overlap; later Boost versions turned it off by default. PUBLIC, so that every
# user of these operations in one program instantiates them the same way.
target_compile_definitions(mnemo_decompose PUBLIC BOOST_ALLOW_DEPRECATED_HEADERS BOOST_GEOMETRY_NO_ROBUSTNESS)
# GCC 12 warns of uninitialised members deep inside Boost.Geometry's overlay (rescale_policy,
# envelope of multi-polygons) once inlined at -O2: false positives in Boost's code, not ours.
target_compile_options(mnemo_decompose PRIVATE -Wno-maybe-uninitialized)
