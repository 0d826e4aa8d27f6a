#pragma once
// The simulated WAM's libbarrett: the BarrettHand's grasp calls.

namespace handover {
class SimulatedWam;
}

namespace barrett {

class Hand {
 public:
  enum { F1 = 1, F2 = 2, F3 = 4, SPREAD = 8, GRASP = F1 | F2 | F3, WHOLE_HAND = GRASP | SPREAD };
  explicit Hand(handover::SimulatedWam& wam) : wam_(wam) {}
  void initialize() const;
  // The simulated hand closes or opens its three fingers on the object as the task's outcome
  // table says; `blocking` is not simulated (both return at once).
  void open(unsigned int whichDigits = WHOLE_HAND, bool blocking = true) const;
  void close(unsigned int whichDigits = WHOLE_HAND, bool blocking = true) const;

 private:
  handover::SimulatedWam& wam_;
};

}  // namespace barrett
