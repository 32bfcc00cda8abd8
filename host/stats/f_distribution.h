#pragma once
/// Quantiles of Fisher's F distribution (Boost.Math), for the joint regions of several measurements
/// whose covariance is estimated from the runs (Hotelling's T^2 is a scaled F).

namespace repose {

/// x such that P(F_{d1,d2} <= x) = p, for p in (0, 1) and d1, d2 > 0.
double FQuantile(double p, double d1, double d2);

/// P(F_{d1,d2} > x), the upper tail: the p-value of an F test, for x >= 0 and d1, d2 > 0.
double FUpperTail(double x, double d1, double d2);

/// The critical value of Hotelling's T^2 for k measurements whose covariance has nu degrees of
/// freedom, at `level`: k nu / (nu - k + 1) F_{k, nu-k+1}(level); as nu grows, chi^2_k. Needs
/// nu >= k.
double HotellingCritical(double level, int k, double nu);

}  // namespace repose
