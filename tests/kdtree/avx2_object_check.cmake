# SPDX-License-Identifier: BSD-3-Clause
# Run by the test Build.Avx2KernelSharesNoSymbolWithTheBaseline: cmake -DNM=... -DOBJECTS=...
# The AVX2 object (modules/kdtree/src/point_tree_knn_avx2.cpp) must define its kernel table
# and no symbol the linker merges across units (weak, or unique global: an inline function
# or a template instantiation with external linkage). Such a symbol is one copy for the
# whole library, and the linker may keep the AVX2 unit's, whose instructions would then run
# from the baseline code on a processor without AVX2.
execute_process(COMMAND ${NM} --defined-only ${OBJECTS} OUTPUT_VARIABLE symbols
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} could not read ${OBJECTS}")
endif()
string(REGEX MATCHALL "[^\n]* [VWu] [^\n]*" shared "${symbols}")
if(shared)
  string(REPLACE ";" "\n" shared "${shared}")
  message(FATAL_ERROR "the AVX2 object defines symbols shared across units:\n${shared}")
endif()
if(NOT symbols MATCHES " [DR] [^\n]*kAvx2KnnKernels")
  message(FATAL_ERROR "the AVX2 object does not define kAvx2KnnKernels:\n${symbols}")
endif()
message(STATUS "the AVX2 object defines kAvx2KnnKernels and no shared symbol")
