#pragma once
// Shrinking a failing trial's fault parameters toward nominal, in the manner of RapidCheck and
// QuickCheck: the smallest departure from nominal that still fails is the easiest to explain.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace handover {

struct ShrinkParameter {
  std::string name;
  double value = 0.0;    // where the failing trial had it
  double nominal = 0.0;  // the fault-free value shrinking moves toward
  // Allowed range; shrinking aims at the nominal value clamped into it.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

struct ShrinkOptions {
  // Stop once no parameter would move by more than this (in the parameter's own unit).
  double tolerance = 1e-3;
  uint64_t max_evaluations = 10000;  // a budget on calls to the predicate
};

struct ShrinkSummary {
  std::vector<ShrinkParameter> parameters;  // still failing, each as close to nominal as found
  uint64_t evaluations = 0;                 // calls to the predicate
  bool budget_exhausted = false;            // max_evaluations reached: maybe not minimal
};

// `fails` gets the parameter values in the order of `failing`, and must return true for them
// as given. Each pass moves every parameter in turn to its target if that still fails, else
// bisects between target and current value, keeping the failing end; passes repeat until one
// changes nothing by more than the tolerance. Throws std::invalid_argument if the start does
// not fail or lies outside its bounds.
ShrinkSummary shrink_failure(const std::vector<ShrinkParameter>& failing,
                             const std::function<bool(const std::vector<double>&)>& fails,
                             const ShrinkOptions& options = {});

}  // namespace handover
