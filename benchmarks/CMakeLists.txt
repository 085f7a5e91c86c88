# SPDX-License-Identifier: GPL-3.0-or-later
# ppeBenchmark: memory bandwidth (a STREAM-like triad), the PPE's sparse matrix-vector product
# against it, and the pressure solvers on PPE matrices of real particle states.
add_executable(ppeBenchmark ppeBenchmark.cpp)
target_link_libraries(ppeBenchmark PRIVATE mps)
set_target_properties(ppeBenchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
