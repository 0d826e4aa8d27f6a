// Fuzzes the STL formula parser (stl/formula.hpp). An accepted formula must also print
// to text that parses back (to_string promises a round trip).
#include <cstdlib>

#include "fuzz_input.hpp"
#include "stl/formula.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = handover::fuzz::as_text(data, size);
  handover::Formula formula;
  try {
    formula = handover::parse_formula(text);
  } catch (const handover::FormulaError&) {
    return 0;
  }
  const std::string printed = handover::to_string(formula);
  if (handover::to_string(handover::parse_formula(printed)) != printed) std::abort();
  return 0;
}
