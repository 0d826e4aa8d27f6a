#include <gtest/gtest.h>

#include "core/edit_distance.hpp"

namespace handover {
namespace {

// Values worked by hand from the definition (optimal string alignment distance).
TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "mass"), 4u);
  EXPECT_EQ(edit_distance("mass", ""), 4u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("seed", "seeds"), 1u);
}

TEST(EditDistance, AnAdjacentSwapIsOneEdit) {
  EXPECT_EQ(edit_distance("trails", "trials"), 1u);
  EXPECT_EQ(edit_distance("ab", "ba"), 1u);
  // Optimal string alignment edits no substring twice: "ca" -> "abc" takes 3, not 2.
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);
}

TEST(EditDistance, IsSymmetric) {
  const char* words[] = {"campaign", "campagin", "scenario", "scenarios", "plant", "palnt"};
  for (const char* a : words)
    for (const char* b : words)
      EXPECT_EQ(edit_distance(a, b), edit_distance(b, a)) << a << " " << b;
}

TEST(EditDistance, NearestSuggestsOnlyATypo) {
  const std::vector<std::string> known = {"task.safe", "outcome.unsafe", "estimator.captured_mass"};
  EXPECT_EQ(nearest("task.saf", known), "task.safe");
  EXPECT_EQ(nearest("estimator.captured_mas", known), "estimator.captured_mass");
  EXPECT_EQ(nearest("controller.tracking_bound", known), "");  // nothing like it
  EXPECT_EQ(nearest("saf", {"safe"}), "");                     // too short to tell
}

}  // namespace
}  // namespace handover
