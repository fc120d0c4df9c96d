// Debian's Simbody is built without NDEBUG and its State changes layout under NDEBUG
// (docs/simbody-traps.md, trap 1). The build strips NDEBUG from every configuration; this test fails
// if a change to the flags brings it back for the code that will include Simbody.
#include <gtest/gtest.h>

namespace {

TEST(BuildFlags, NdebugIsNotDefinedInAnyConfiguration) {
#ifdef NDEBUG
  const bool ndebug = true;
#else
  const bool ndebug = false;
#endif
  EXPECT_FALSE(ndebug) << "NDEBUG is defined: Simbody clients would crash in Release builds";
}

TEST(BuildFlags, EigenRunsWithoutItsAsserts) {
#ifdef EIGEN_NO_DEBUG
  const bool eigen_no_debug = true;
#else
  const bool eigen_no_debug = false;
#endif
  EXPECT_TRUE(eigen_no_debug) << "EIGEN_NO_DEBUG should be defined, since NDEBUG is not";
}

}  // namespace
