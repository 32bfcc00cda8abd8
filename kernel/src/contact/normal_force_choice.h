#pragma once
/// The contact law's choices read at run time (hertz_mindlin.h), in a header of their own so that
/// the passes' interface (contact_pass.h) names them without the lane types.

namespace dem {

/// The law's choices that are read at run time ([model] of a scene file; docs/design.md's are the
/// defaults), each the same for every contact of a pass: the rolling size mu_r |F| R takes the
/// Hertz part F_n or, rollingTotal, |F_n + F_nd| (the passes pick it); the Coulomb limit mu_s |F|
/// takes |F_n + F_nd| or, coulombElastic, F_n; the normal damper takes the half-step velocity the
/// pass sees or, dampEndOfStep, the pair's end-of-step velocity. Each picks one of two values (a
/// branch that never mispredicts); as template flags they multiplied the variants of every pass,
/// which the sanitizer build took minutes to compile.
struct NormalForceChoice {
  bool rollingTotal = false;
  bool coulombElastic = false;
  bool dampEndOfStep = false;
};

}  // namespace dem
