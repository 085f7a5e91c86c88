// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Private to libmps/pressure: the stopping test of the conjugate-gradient iterations
//  (conjugateGradient.cpp, preconditionedConjugateGradient.cpp), that of Eigen's
//  ConjugateGradient: stop once |r|^2 < tolerance^2 |b|^2 on the recursively updated residual.
#include <Eigen/Core>

namespace mps
{
struct StoppingTest
{
    double bNorm2 = 0;    // |b|^2; zero means b = 0, whose solution x = 0 needs no iteration
    double threshold = 0; // tolerance^2 |b|^2, or the least normal double if that is smaller
};

//- The test for A x = b. |b|^2 is a parallelSum, so it does not depend on the thread count.
StoppingTest stoppingTest(const Eigen::VectorXd& b, double tolerance);
} // namespace mps
