#pragma once
// The simulated WAM's libbarrett: its clock.

namespace barrett {

// Seconds on the WAM's clock: on the simulated WAM, the simulated time of the tick in progress
// (the time of the latest tick outside one).
double highResolutionSystemTime();

}  // namespace barrett
