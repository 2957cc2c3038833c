// The kernels the stress cases compare a student's code with: the
// tutorial's formulas (naive_kernels.h) and the robust ones
// (robust_kernels.h), each in float, double or long double. Used by the
// numerics bench and the tests, never by the grader's lesson (which measures
// the code linked in, linked_kernels): a student edition leaves these files out.
#pragma once

#include "grader/robustness/stress/stress.h"

namespace rt::stress {

// digits: the precision (24 float, 53 double, 64 long double).
Kernels naive_kernels(int digits = 53);
Kernels robust_kernels(int digits = 53);

}  // namespace rt::stress
