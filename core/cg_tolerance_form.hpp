// The form of the c.g. offset's roll moment in DELCG's roll balance (docs/physics.md §4,
// step 3), apart from core/cg_tolerance.hpp so that the RPM-FLEXCOR iteration options can
// name it without the whole analysis.
#pragma once

namespace rollres::core {

enum class DcgForm {
  self_trim,    // -K1 dcg + K2 dcg^2: the offset also trims the vehicle through i X Delta (default;
                // gives the dynamic lock-in threshold to 0.2% wherever it has a root)
  seed_linear,  // K2 = 0, dcg_req = D_t / K1: the seed's text (seed 4.5). Does not match the
                // dynamics (non-conservative in coast, predicts lock-in under thrust that does not
                // happen): offered for comparison with the seed's figures only
};
const char* to_string(DcgForm f);
// One sentence on what the form means against the dynamics, for results.
const char* describe(DcgForm f);

}  // namespace rollres::core
