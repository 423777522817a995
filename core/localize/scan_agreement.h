#pragma once

// Whether the latest scan agrees with a verdict: the fix rule's accuracy condition
// (GlobalLocalizer, GlobalSearchConfig: the fix). A hypothesis' evidence is capped
// per observation and weighed by the scan's novelty (hypothesis_set.h), so a lead
// can outlast scans that each say the opposite: while the robot turns on the spot
// it gathers a fraction of an observation a scan, and a place found late (after a
// lost track) joins behind a history that the wrong places fitted. The pose it
// then fixes is precise (its covariance is that of its own basin) but in the wrong
// basin, which no curvature can see: only another hypothesis that explains the
// same scan better can. fr079, whole log: a re-fix 0.8 m off (fit 0.13, sigma
// 2 cm) 7 nats ahead of a hypothesis at the true place that fit 0.07 on it.
//
// The scan contradicts `candidate` when another hypothesis of the set explains it
// better by more than one observation may count
// (GlobalSearchConfig::observation_cap_nats(), in the set's own evidence: the
// most a single scan may say against it). A verdict of dominance_nats is made of
// at least evidence_min_scans such observations; a scan that alone says as much
// the other way means the verdict is not the scan's.

#include "core/localize/global_config.h"
#include "core/localize/hypothesis_set.h"

namespace psoloc {

bool scan_contradicts(const HypothesisSet& set, const TrackedHypothesis& candidate,
                      const GlobalSearchConfig& config);

}  // namespace psoloc
