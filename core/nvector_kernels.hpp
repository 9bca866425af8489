// Short-vector kernels for SUNDIALS' serial N_Vector.
//
// CVODE spends most of a step of our 8-state motion system inside N_Vector operations
// (callgrind: N_VLinearSum alone ~30% of a run, ~190 instructions per call on 8 values),
// not in the right-hand side. install_short_vector_kernels() replaces the operations CVODE
// and its fixed-point solver use on a serial vector with plain loops over the data,
// including the fused and vector-array operations (which the library otherwise emulates
// with repeated N_VLinearSum calls). The data layout stays N_Vector_Serial, so
// N_VGetArrayPointer and every other operation keep working; clones copy the table, so
// installing on the template vector before CVodeInit covers every vector CVODE makes.
//
// The kernels compute what the serial versions compute (tests/core/nvector_kernels_test.cpp
// checks each against the library's own), in the same summation order for the norms.
#pragma once

struct _generic_N_Vector;

namespace rollres::core {

// v must be a serial vector (N_VNew_Serial). Throws std::invalid_argument otherwise.
void install_short_vector_kernels(_generic_N_Vector* v);

}  // namespace rollres::core
