#pragma once

#include <cmath>

namespace ompl_cdr
{
/// \brief std::remainder(x, 2 pi), bit for bit, for a compare or two where |x| < 3 pi (std::remainder is
/// an exact division loop in glibc, a visible share of cutting a plan into pieces).
///
/// The remainder is x itself for |x| < pi, and x - 2 pi (x + 2 pi) for pi < |x| < 3 pi when that lies
/// strictly inside (-pi, pi): the subtraction is exact there (Sterbenz's lemma, pi <= |x| <= 4 pi) and the
/// quotient's nearest integer is 1 (-1) alone. Ties (odd multiples of pi), a zero remainder (whose sign
/// is x's), larger angles and NaN go to std::remainder.
inline double wrapToPi(double x)
{
    constexpr double twoPi = 2.0 * M_PI;
    if (x > -M_PI && x < M_PI)
        return x;
    const double r = x > 0.0 ? x - twoPi : x + twoPi;
    if (x > -2.0 * twoPi && x < 2.0 * twoPi && r > -M_PI && r < M_PI && r != 0.0)
        return r;
    return std::remainder(x, twoPi);
}
}  // namespace ompl_cdr
