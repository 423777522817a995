#include "core/localize/scan_agreement.h"

#include <algorithm>

namespace psoloc {

bool scan_contradicts(const HypothesisSet& set, const TrackedHypothesis& candidate,
                      const GlobalSearchConfig& config) {
  const double cap = config.observation_cap_nats();
  return std::any_of(set.hypotheses().begin(), set.hypotheses().end(),
                     [&](const TrackedHypothesis& other) {
                       return other.id != candidate.id &&
                              set.scan_evidence(candidate.fitness_m, other.fitness_m) < -cap;
                     });
}

}  // namespace psoloc
