#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>

#include "detector/grouping.h"
#include "tests/test_scenes.h"

using dockring::Arc;
using dockring::ArcQuadrant;
using dockring::Ellipse;

namespace {

// Longest arc of quarter q whose middle lies within `radius` of (x, y).
int longestArc(const dockring::ArcSet& set, ArcQuadrant q, double x, double y, double radius) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(set.arcs.size()); ++i) {
    const Arc& a = set.arcs[i];
    if (a.quadrant != q || (a.mid - Eigen::Vector2d(x, y)).norm() > radius) continue;
    if (best < 0 || a.size() > set.arcs[best].size()) best = i;
  }
  return best;
}

// findTriplets' triplets; `scratch` keeps its pairs.
std::vector<dockring::ArcTriplet> tripletsOf(const dockring::ArcSet& arcs,
                                             const dockring::GroupingOptions& o,
                                             dockring::GroupingScratch* scratch) {
  std::vector<dockring::ArcTriplet> triplets;
  dockring::findTriplets(arcs, o, scratch, &triplets);
  return triplets;
}

// Twelve dark disks in a row.
cv::Mat twelveDisks() {
  cv::Mat img(120, 480, CV_8UC1, cv::Scalar(180));
  for (int i = 0; i < 12; ++i) dockring::test::fillEllipse(img, {20.0 + 38 * i, 60, 15, 15, 0}, 40);
  return img;
}

}  // namespace

TEST_CASE("eq. 4: only the next quarter is adjacent") {
  CHECK(dockring::quadrantsAdjacent(ArcQuadrant::I, ArcQuadrant::II));
  CHECK(dockring::quadrantsAdjacent(ArcQuadrant::IV, ArcQuadrant::I));
  CHECK_FALSE(dockring::quadrantsAdjacent(ArcQuadrant::I, ArcQuadrant::III));
  CHECK_FALSE(dockring::quadrantsAdjacent(ArcQuadrant::II, ArcQuadrant::I));
}

TEST_CASE("arcs of one ellipse pass eqs. 5 and 6; chord centres: median within 1 px, all 2.5") {
  std::mt19937 rng(21);
  const dockring::GroupingOptions o;
  std::vector<double> errors;
  for (int i = 0; i < 30; ++i) {
    const Ellipse e = dockring::test::randomEllipse(rng, {480, 360}, 25, 160, 0.4);
    const auto s =
        dockring::test::edgesAndArcs(dockring::test::ellipseImage({480, 360}, e, 40, 200));
    INFO("ellipse " << i << ": " << e.x << "," << e.y << " a " << e.a << " b " << e.b << " angle "
                    << e.angleRad);
    int ids[4];
    for (int q = 0; q < 4; ++q) {
      ids[q] = longestArc(s.arcs, static_cast<ArcQuadrant>(q), e.x, e.y, 2 * e.a);
      REQUIRE(ids[q] >= 0);
    }
    for (int q = 0; q < 4; ++q) {
      const Arc& first = s.arcs.arcs[ids[q]];
      const Arc& second = s.arcs.arcs[ids[(q + 1) % 4]];
      CHECK(dockring::positionConstraint(first, second, o.positionTolerance));
      CHECK(dockring::tangentConstraint(first, second, o.tangentTolerance, o.tangentSlope));
      Eigen::Vector2d c;
      std::vector<Eigen::Vector2d> mids;
      REQUIRE(dockring::pairCentre(s.arcs, first, second, o.chordSamples, &mids, &c));
      errors.push_back((c - Eigen::Vector2d(e.x, e.y)).norm());
      CHECK(errors.back() < 2.5);
    }
  }
  std::sort(errors.begin(), errors.end());
  CHECK(errors[errors.size() / 2] < 1.0);
}

TEST_CASE("arcs of two different ellipses fail the pair constraints or the centre test") {
  std::mt19937 rng(22);
  const dockring::GroupingOptions o;
  for (int i = 0; i < 30; ++i) {
    // Two ellipses side by side, each in its half of the frame.
    const Ellipse e1 = dockring::test::randomEllipse(rng, {320, 360}, 20, 120, 0.4);
    Ellipse e2 = dockring::test::randomEllipse(rng, {320, 360}, 20, 120, 0.4);
    e2.x += 320;
    cv::Mat img = dockring::test::ellipseImage({640, 360}, e1, 40, 200);
    dockring::test::fillEllipse(img, e2, 40);
    const auto s = dockring::test::edgesAndArcs(img);
    dockring::GroupingScratch scratch;
    const std::vector<dockring::ArcTriplet> triplets = tripletsOf(s.arcs, o, &scratch);
    bool found1 = false, found2 = false;
    for (const auto& t : triplets) {
      int left = 0;
      for (int id : t.arcs) left += s.arcs.arcs[id].mid.x() < 320 ? 1 : 0;
      CHECK((left == 0 || left == 3));  // never mixed
      (left == 3 ? found1 : found2) = true;
    }
    CHECK(found1);
    CHECK(found2);
  }
}

TEST_CASE("concentric ellipses: the inner arc and the outer arc fail the tangent test") {
  const Ellipse inner{240, 180, 60, 45, 0.2}, outer{240, 180, 110, 85, 0.2};
  cv::Mat img = dockring::test::ellipseImage({480, 360}, outer, 120, 220);
  dockring::test::fillEllipse(img, inner, 30);
  const auto s = dockring::test::edgesAndArcs(img);
  const int i1 = longestArc(s.arcs, ArcQuadrant::I, 240, 180, 75);    // inner I
  const int o2 = longestArc(s.arcs, ArcQuadrant::II, 240, 180, 400);  // outer II (longest)
  REQUIRE(i1 >= 0);
  REQUIRE(o2 >= 0);
  REQUIRE(s.arcs.arcs[o2].size() > s.arcs.arcs[i1].size());
  const dockring::GroupingOptions o;
  CHECK_FALSE(dockring::tangentConstraint(s.arcs.arcs[i1], s.arcs.arcs[o2], o.tangentTolerance,
                                          o.tangentSlope));
}

TEST_CASE("grouping is bounded on clutter") {
  cv::Mat img(360, 480, CV_8UC1, cv::Scalar(100));
  dockring::test::addNoise(img, 60, 5);
  const auto s = dockring::test::edgesAndArcs(img);
  dockring::GroupingOptions o;
  o.maxTriplets = 50;
  dockring::GroupingScratch scratch;
  CHECK(tripletsOf(s.arcs, o, &scratch).size() <= 50);
}

TEST_CASE("pair centres found on demand: the same triplets and two-arc pairs as found for all") {
  // Forty ellipses, some overlapping: many pairs, within an ellipse and across two.
  std::mt19937 rng(23);
  cv::Mat img(360, 480, CV_8UC1, cv::Scalar(170));
  for (int i = 0; i < 40; ++i) {
    dockring::test::fillEllipse(img, dockring::test::randomEllipse(rng, {480, 360}, 8, 50, 0.4),
                                i % 2 ? 40 : 110);
  }
  dockring::test::addNoise(img, 5, 8);
  const auto s = dockring::test::edgesAndArcs(img);
  dockring::GroupingOptions o;
  o.maxPairFits = 200;
  o.centreToleranceRelative = 0;  // one fixed tolerance, for the eager triplets below
  dockring::GroupingScratch scratch;
  const std::vector<dockring::ArcTriplet> triplets = tripletsOf(s.arcs, o, &scratch);
  REQUIRE(triplets.size() < static_cast<size_t>(o.maxTriplets));

  // Every candidate pair's centre, as if found eagerly.
  std::vector<Eigen::Vector2d> mids;
  std::vector<dockring::ArcPair> centred[4];
  int unknown = 0;
  for (int q = 0; q < 4; ++q) {
    for (const dockring::ArcPair& p : scratch.candidates[q]) {
      unknown += p.centreState == dockring::ArcPair::Centre::Unknown;
      dockring::ArcPair withCentre = p;
      if (dockring::pairCentre(s.arcs, s.arcs.arcs[p.first], s.arcs.arcs[p.second], o.chordSamples,
                               &mids, &withCentre.centre)) {
        centred[q].push_back(withCentre);
      }
    }
  }
  INFO("candidate pairs " << scratch.candidates[0].size() + scratch.candidates[1].size() +
                                 scratch.candidates[2].size() + scratch.candidates[3].size()
                          << ", centred "
                          << centred[0].size() + centred[1].size() + centred[2].size() +
                                 centred[3].size());
  CHECK(unknown > 0);  // some centres were never needed
  // The two-arc pairs: the first maxPairFits centred pairs, in quarter order.
  std::vector<std::pair<int, int>> expected, got;
  for (const auto& list : centred) {
    for (const auto& p : list) {
      if (expected.size() < static_cast<size_t>(o.maxPairFits)) {
        expected.push_back({p.first, p.second});
      }
    }
  }
  for (const auto& list : scratch.pairs) {
    for (const auto& p : list) got.push_back({p.first, p.second});
  }
  REQUIRE(expected.size() == static_cast<size_t>(o.maxPairFits));
  CHECK(got == expected);
  // The triplets: every two centred pairs sharing an arc whose centres agree.
  std::vector<std::array<int, 3>> want, have;
  for (int q = 0; q < 4; ++q) {
    for (const auto& p1 : centred[q]) {
      for (const auto& p2 : centred[(q + 1) % 4]) {
        if (p2.first != p1.second || (p1.centre - p2.centre).norm() > o.centreTolerance) continue;
        want.push_back({p1.first, p1.second, p2.second});
      }
    }
  }
  for (const auto& t : triplets) have.push_back({t.arcs[0], t.arcs[1], t.arcs[2]});
  std::sort(want.begin(), want.end());
  std::sort(have.begin(), have.end());
  CHECK(!want.empty());
  CHECK(have == want);
}

TEST_CASE("a pair bound per quarter leaves triplets where quarter I's pairs would take it all") {
  // Quarter I's arc of each disk pairs with quarter II's arcs of its own disk and of those to
  // its left, so quarter I alone has more pairs than the bound.
  const auto s = dockring::test::edgesAndArcs(twelveDisks());
  dockring::GroupingOptions o;
  o.maxPairs = 24;
  dockring::GroupingScratch scratch;
  const std::vector<dockring::ArcTriplet> shared = tripletsOf(s.arcs, o, &scratch);
  INFO("quarter I pairs " << scratch.candidates[0].size());
  CHECK(scratch.candidates[0].size() == 24);
  CHECK(scratch.candidates[1].empty());
  CHECK(shared.empty());

  o.pairBoundPerQuarter = true;
  const std::vector<dockring::ArcTriplet> perQuarter = tripletsOf(s.arcs, o, &scratch);
  for (int q = 0; q < 4; ++q) CHECK(scratch.candidates[q].size() <= 6);
  REQUIRE_FALSE(perQuarter.empty());
  // Each triplet's arcs are of one disk.
  for (const dockring::ArcTriplet& t : perQuarter) {
    const double x = s.arcs.arcs[t.arcs[0]].mid.x();
    for (int id : t.arcs) CHECK(std::abs(s.arcs.arcs[id].mid.x() - x) < 30);
  }
}

TEST_CASE("with the triplet bound per quarter, triplets start in every quarter") {
  // Each disk makes triplets starting in all four quarters, more than the bound.
  const auto s = dockring::test::edgesAndArcs(twelveDisks());
  dockring::GroupingOptions o;
  o.maxTriplets = 8;
  auto startsPerQuarter = [&] {
    dockring::GroupingScratch scratch;
    const std::vector<dockring::ArcTriplet> triplets = tripletsOf(s.arcs, o, &scratch);
    REQUIRE(triplets.size() == 8);
    std::array<int, 4> starts = {0, 0, 0, 0};
    for (const auto& t : triplets) ++starts[static_cast<int>(s.arcs.arcs[t.arcs[0]].quadrant)];
    return starts;
  };
  // Spent in quarter order, quarter I's triplets take the whole bound.
  CHECK(startsPerQuarter() == std::array<int, 4>{8, 0, 0, 0});
  o.tripletBoundPerQuarter = true;
  CHECK(startsPerQuarter() == std::array<int, 4>{2, 2, 2, 2});
}
