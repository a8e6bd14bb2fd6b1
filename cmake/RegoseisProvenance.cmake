# Every result file names the version and git commit that made it. The commit is
# read at build time (not configure time) by cmake/write_provenance.cmake, so a
# rebuild after a commit never reports a stale hash.

set(REGOSEIS_PROVENANCE_CPP "${CMAKE_BINARY_DIR}/generated/provenance_build.cpp")
add_custom_target(regoseis_provenance_stamp
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${REGOSEIS_PROVENANCE_CPP}
    -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_provenance.cmake
  BYPRODUCTS ${REGOSEIS_PROVENANCE_CPP}
  COMMENT "Reading the git commit for provenance"
  VERBATIM)
