#pragma once
// A campaign's result as a JUnit suite, for CI: one test case per requirement, failing unless
// the requirement is met (an undecided one fails too: the campaign did not show it holds);
// without requirements, one per property, failing when any trial failed it (outcome.*
// indicators never fail); and an error case per trial that threw.
#include <functional>
#include <string>

#include "campaign/campaign_runner.hpp"
#include "campaign/junit_xml.hpp"

namespace handover {

// The worst trial failing a property and how to rerun it, for a failure's text; empty when no
// trial failed it (or the caller knows no counterexamples).
using CounterexampleText = std::function<std::string(const std::string& property)>;

// Cases are named "<property> >= <threshold>" (or the property), with `name`, the campaign's
// name, as their class; the suite's time is the campaign's wall time, shared by every case.
JUnitTestSuite campaign_junit(const std::string& name, const CampaignSummary& summary,
                              const CounterexampleText& counterexample);

}  // namespace handover
