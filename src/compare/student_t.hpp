#pragma once
// Student's t distribution, for the ensemble rule (ensemble_rule.hpp): the
// spread a new draw of a normal quantity may lie off a mean of N draws, in
// units of their sample sd, when that sd is itself estimated from them.
namespace soilbin {

// P(T <= t) for T with `dof` degrees of freedom (dof > 0).
double student_t_cdf(double t, double dof);

// The t with P(T <= t) = p, for 0.5 <= p < 1.
double student_t_quantile(double p, double dof);

}  // namespace soilbin
