#pragma once
// The pagmo2 optimisers of campaign/falsification.hpp (CMA-ES, xNES, simulated annealing, DE,
// SaDE, PSO). Only pagmo_falsification.cpp includes pagmo's headers (they pull in Boost and are
// slow to compile).
#include "campaign/falsification_search.hpp"

namespace handover {

// pagmo's optimisers need finite fitness: a robustness of ±inf (a property over mode signals
// holds or fails without a finite margin) is handed to them as ±this. The summary keeps ±inf.
inline constexpr double kInfiniteRobustnessStandIn = 1e6;

// Runs search.options().optimiser (one of pagmo's) until the search is done: a population of
// options().population uniform draws (evaluated as one batch), then the optimiser, restarted
// from its last population whenever it stops on its own tolerances. The search runs over the
// unit cube mapped onto the box, so every parameter moves on the same scale. Seeded by
// options().seed. Throws std::invalid_argument for a population pagmo cannot use (below 7).
void minimise_with_pagmo(FalsificationSearch& search);

}  // namespace handover
