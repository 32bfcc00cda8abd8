#include "stats/student_t.h"

#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace repose {

double StudentTTwoSided(double level, double dof) {
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("StudentTTwoSided: level must be in (0, 1)");
  if (!(dof > 0.0)) throw std::invalid_argument("StudentTTwoSided: degrees of freedom must be > 0");
  const double p = 0.5 + 0.5 * level;
  if (std::isinf(dof)) return boost::math::quantile(boost::math::normal_distribution<double>(), p);
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

}  // namespace repose
