// The exact oracle's certificates (oracle::cgal): they must give the same verdict and band flag as
// CGAL::Polytope_distance_d alone, and they must settle the far near-parallel cases on which that
// QP runs practically forever (the regression: an obb and a sphere near (2e3, -4e3, -2e3)).
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using fw::cases::Case;
using fw::collision::Algorithm;
using fw::collision::collidesWith;
using oracle::cgal::Method;

// The case that hung CGAL::Polytope_distance_d (family near_parallel_edges, coordinates ~4e3).
constexpr const char* kHangCase =
    R"({"a": {"type": "obb", "params": [-1.21471882, -2.00448394, -2.82929111, 2.3319509, 3.3039825, 2.06309772], )"
    R"("world": [-0.863692462, -0.457985312, 0.210439384, 0, -0.406477392, 0.386056423, -0.828091919, 0, 0.298012435, )"
    R"(-0.80075556, -0.519595027, 0, 1972.67944, -3905.125, -1755.18713, 1]}, "b": {"type": "sphere", "params": )"
    R"([-0.201235369, 0.353313774, -0.57649827, 3.61972809], "world": [-0.86365062, -0.458200872, 0.210141614, 0, )"
    R"(-0.406136721, 0.385548562, -0.828495622, 0, 0.298597604, -0.800876915, -0.519071817, 0, 1977.61121, -3900.69775, )"
    R"(-1749.41785, 1]}})";

TEST(OracleCertificates, FarNearParallelObbSphereIsSettledWithoutTheQp) {
  const Case c = fw::cases::parseCase(kHangCase);
  const oracle::cgal::OracleStats before = oracle::cgal::oracleStats();
  const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
  const oracle::cgal::OracleStats after = oracle::cgal::oracleStats();
  EXPECT_EQ(after.qp, before.qp) << "the certificate did not settle the case";
  EXPECT_GT(after.certified, before.certified);
  // The reference: the robust collider, whose answer is right outside the band.
  ASSERT_FALSE(v.inBand);
  EXPECT_EQ(v.collides, collidesWith(c.a, c.b, Algorithm::Robust));
  EXPECT_EQ(v.collides, oracle::cgal::judge(c.b, c.a).collides);
}

// Siblings: near_parallel_edges cases (coordinates 1e3..1e4) must be settled by certificates
// (almost always) and agree with robust outside the band.
TEST(OracleCertificates, FarNearParallelCasesRarelyReachTheQp) {
  fw::cases::RandomSource draw(4000);
  const oracle::cgal::OracleStats before = oracle::cgal::oracleStats();
  int wrong = 0;
  std::string firstWrong;
  for (int i = 0; i < 3000; ++i) {
    const Case c = fw::cases::generateCase(draw, 2);
    const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
    if (v.collides != collidesWith(c.a, c.b, Algorithm::Robust) && !v.inBand && ++wrong == 1) {
      firstWrong = fw::cases::formatCase(c);
    }
  }
  const oracle::cgal::OracleStats after = oracle::cgal::oracleStats();
  EXPECT_EQ(wrong, 0) << firstWrong;
  const auto certified = after.certified - before.certified, qp = after.qp - before.qp;
  EXPECT_GT(certified, 1000u);
  EXPECT_LE(qp * 100, certified) << "more than 1% of the leaf pairs still reach the QP";
  RecordProperty("qp", std::to_string(qp));
  RecordProperty("certified", std::to_string(certified));
}

// The certificates against the QP alone, on every family but near_parallel_edges (where the QP
// alone can take practically forever): identical verdicts and band flags.
class OracleMethods : public ::testing::TestWithParam<int> {};

TEST_P(OracleMethods, CertificatesGiveTheQpVerdictAndBand) {
  const int family = GetParam();
  fw::cases::RandomSource draw(7000 + static_cast<std::uint64_t>(family));
  int verdicts = 0, bands = 0;
  std::string first;
  for (int i = 0; i < 1500; ++i) {
    const Case c = fw::cases::generateCase(draw, family);
    const oracle::cgal::Verdict fast = oracle::cgal::judge(c.a, c.b, Method::Certified);
    const oracle::cgal::Verdict qp = oracle::cgal::judge(c.a, c.b, Method::QpOnly);
    if (fast.collides != qp.collides && ++verdicts == 1) first = fw::cases::formatCase(c);
    bands += fast.inBand != qp.inBand;
  }
  EXPECT_EQ(verdicts, 0) << "first differing case: " << first;
  EXPECT_EQ(bands, 0);
}

INSTANTIATE_TEST_SUITE_P(Families, OracleMethods, ::testing::Values(0, 1, 3, 4, 5, 6, 7, 8),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return fw::cases::familyNames()[static_cast<std::size_t>(info.param)];
                         });

}  // namespace
