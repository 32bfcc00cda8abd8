#pragma once
/// Quantiles of Student's t distribution (Boost.Math), for intervals whose scatter is estimated
/// from a few runs: with nu degrees of freedom the 95% two-sided multiplier is 12.7 at nu = 1,
/// 4.30 at 2, 2.78 at 4 and 1.96 only as nu grows without bound.

namespace repose {

/// The two-sided multiplier: t such that P(|T_nu| <= t) = level, for level in (0, 1) and nu > 0
/// (nu may be fractional, as a pooled or Satterthwaite estimate's is; infinity gives the normal).
double StudentTTwoSided(double level, double dof);

}  // namespace repose
