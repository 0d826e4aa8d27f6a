#pragma once
// The simulated WAM's libbarrett: the systems barrett_arm.cpp uses.
#include "barrett/systems/abstract/system.h"
#include "barrett/systems/helpers.h"
#include "barrett/systems/real_time_execution_manager.h"
#include "barrett/systems/wam.h"
