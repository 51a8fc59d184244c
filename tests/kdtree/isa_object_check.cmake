# SPDX-License-Identifier: BSD-3-Clause
# Run by the tests Build.<ISA>KernelSharesNoSymbolWithTheBaseline:
#   cmake -DNM=... -DOBJECTS=... -DTABLE=... -P isa_object_check.cmake
# An object compiled for an instruction set beyond the baseline (the point tree's
# point_tree_knn_avx2.cpp and point_tree_knn_sse42.cpp) must define its kernel table and no
# symbol the linker merges across units (weak, or unique global: an inline function or a
# template instantiation with external linkage). Such a symbol is one copy for the whole
# library, and the linker may keep this unit's, whose instructions would then run from the
# baseline code on a processor without them.
execute_process(COMMAND ${NM} --defined-only ${OBJECTS} OUTPUT_VARIABLE symbols
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} could not read ${OBJECTS}")
endif()
string(REGEX MATCHALL "[^\n]* [VWu] [^\n]*" shared "${symbols}")
if(shared)
  string(REPLACE ";" "\n" shared "${shared}")
  message(FATAL_ERROR "${OBJECTS} defines symbols shared across units:\n${shared}")
endif()
if(NOT symbols MATCHES " [DR] [^\n]*${TABLE}")
  message(FATAL_ERROR "${OBJECTS} does not define ${TABLE}:\n${symbols}")
endif()
message(STATUS "${OBJECTS} defines ${TABLE} and no shared symbol")
