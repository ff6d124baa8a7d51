// Tapered whips (issue 19, thesis section 9.2 citing Goriely and McMillen 2002):
// a whip's node masses made geometric from handle to tip at the same total
// mass M,
//   m_i = M w_i / sum_j w_j,   w_i = taper^((i-1)/(N-1)),   so m_N / m_1 = taper,
// with the lengths kept, and one of two rules for the springs and dampers:
//   - uniform: k_i and b_i stay the base whip's (the fitted whip's at every node);
//   - mass-scaled: k_i = k_i' m_i / m_i', b_i = b_i' m_i / m_i' (' the base whip's
//     node i), so that each link's local frequency sqrt(k_i / (m_i l_i^2)) and
//     its b_i / m_i stay the uniform whip's.
// taper = 1 gives the base whip back (uniform rule; to round-off if the base is uniform).
#pragma once
#include <string>

#include "core/builders.hpp"

namespace whip {

enum class TaperStiffness { uniform, mass_scaled };
// "uniform" | "mass-scaled"; InputError naming the value otherwise.
TaperStiffness parse_taper_stiffness(const std::string& name);
const char* to_string(TaperStiffness rule);

// The base whip tapered; throws InputError for a taper that is not finite and > 0.
WhipSpec tapered_whip(const WhipSpec& base, double taper, TaperStiffness rule);

}  // namespace whip
