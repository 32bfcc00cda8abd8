#include "stats/f_distribution.h"

#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

namespace repose {

double FQuantile(double p, double d1, double d2) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("FQuantile: p must be in (0, 1)");
  if (!(d1 > 0.0 && d2 > 0.0)) throw std::invalid_argument("FQuantile: degrees of freedom must be > 0");
  return boost::math::quantile(boost::math::fisher_f_distribution<double>(d1, d2), p);
}

double FUpperTail(double x, double d1, double d2) {
  if (!(d1 > 0.0 && d2 > 0.0)) throw std::invalid_argument("FUpperTail: degrees of freedom must be > 0");
  if (!(x > 0.0)) return 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f_distribution<double>(d1, d2), x));
}

double HotellingCritical(double level, int k, double nu) {
  if (k < 1) throw std::invalid_argument("HotellingCritical: k must be >= 1");
  if (std::isinf(nu)) return boost::math::quantile(boost::math::chi_squared_distribution<double>(k), level);
  if (!(nu >= k)) throw std::invalid_argument("HotellingCritical: needs nu >= k");
  const double d2 = nu - k + 1.0;
  return k * nu / d2 * FQuantile(level, k, d2);
}

}  // namespace repose
