#include "core/flex/fin_coupling.hpp"

#include <limits>

#include "core/format.hpp"

namespace rollres::core::flex {

FinEffect fin_effect(const FinCoupling& f, double mach, double qbar_pa) {
  FinEffect e;
  const fins::FinAero aero = fins::estimate_fin_aero(f.planform, mach);
  const fins::FinStaticResult r = fins::fin_static_aeroelastic(f.planform, f.stiffness, aero, qbar_pa);
  e.divergence_qbar_pa = r.can_diverge ? r.divergence_qbar_pa : std::numeric_limits<double>::infinity();
  if (r.diverged) {
    e.message = "the fins are past their divergence dynamic pressure (" + format_number(r.divergence_qbar_pa, 6) +
                " Pa, qbar " + format_number(qbar_pa, 6) + " Pa): the fin coupling is left out";
    return e;
  }
  e.applied = true;
  e.lift = r.effectiveness_uniform;
  e.roll = r.effectiveness_roll;
  return e;
}

}  // namespace rollres::core::flex
