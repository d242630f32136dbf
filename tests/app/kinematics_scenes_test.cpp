// The scenes of handbook 2.2 and 2.3 (animations and kinematics), driven frame by frame and read
// off their frames: what each mechanism or simulation must do, as the handbook states it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "og/app/frame_json.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/core/error.h"
#include "og/core/null_space.h"
#include "og/core/rand_num.h"
#include "og/geo2d/param_curve2d.h"
#include "scene_tools.h"

namespace og {
namespace {

using namespace scene_tools;

P2d TheMark(const Frame& frame, const Color& col, Real radius) {
  const auto marks = Marks(frame, col, radius);
  EXPECT_EQ(marks.size(), 1u);
  if (marks.empty()) throw Error("no mark");
  return marks[0];
}

bool HasText(const Frame& frame, const std::string& part) {
  for (const auto& item : frame.items)
    if (const auto* t = std::get_if<Text>(&item))
      if (t->text.find(part) != std::string::npos) return true;
  return false;
}

// Every coordinate of every primitive is finite: no NaN reaches a renderer.
void ExpectFinite(const Frame& frame, const std::string& what) {
  auto finite = [](const P3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  for (const auto& item : frame.items) {
    if (const auto* l = std::get_if<Polyline>(&item)) {
      for (const P3d& p : l->points) ASSERT_TRUE(finite(p)) << what;
    }
    if (const auto* f = std::get_if<FilledPolygon>(&item)) {
      for (const auto& loop : f->loops)
        for (const P3d& p : loop) ASSERT_TRUE(finite(p)) << what;
    }
    if (const auto* a = std::get_if<CircleArc>(&item)) {
      ASSERT_TRUE(std::isfinite(a->center.x) && std::isfinite(a->center.y) && std::isfinite(a->radius)) << what;
    }
    if (const auto* t = std::get_if<Text>(&item)) {
      ASSERT_TRUE(finite(t->position)) << what;
    }
    if (const auto* m = std::get_if<Mesh>(&item)) {
      for (const P3d& p : m->vertices) ASSERT_TRUE(finite(p)) << what;
    }
  }
}

std::vector<int> Keys(const std::string& text) { return ParseKeys(text); }

TEST(Fourbar, CouplerPointsKeepTheirDistancesToTheJointsOverAFullTurn) {
  SceneRunner runner = Runner("fourbar");
  runner.Start();
  // the joints A, B are black discs of radius 0.18; the coupler points red, blue, green of 0.15
  Real ra = -1, rb = -1;
  for (int k = 1; k <= 181; k += 4) {  // 2° a frame: a full turn
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, "fourbar");
    // A and B: the black discs of 0.18 that are not the fixed joints L (−4, −3) and M (3, −3)
    std::vector<P2d> joints;
    for (const P2d& p : Marks(frame, Black, 0.18))
      if (!p.IsNear(P2d(-4, -3)) && !p.IsNear(P2d(3, -3))) joints.push_back(p);
    ASSERT_EQ(joints.size(), 2u);
    const P2d red = TheMark(frame, Red, 0.15);
    if (ra < 0) {
      ra = red.Distance(joints[0]);
      rb = red.Distance(joints[1]);
      EXPECT_NEAR(ra, rb, 1e-12) << "the red point is the midpoint of AB";
    }
    EXPECT_NEAR(red.Distance(joints[0]), ra, 1e-9) << "frame " << k;
    EXPECT_NEAR(red.Distance(joints[1]), rb, 1e-9) << "frame " << k;
    EXPECT_NEAR(joints[0].Distance(joints[1]), 6, 1e-9) << "the coupler rod AB";
  }
}

TEST(Window, KeysMoveBAndCByTheirStepsAndDoubleOrHalveThem) {
  SceneRunner runner = Runner("window");
  // k k: B up 0.2; i: B's step 0.2; k: up 0.2 more; j: down 0.2; u: step 0.1 again; j: down 0.1
  runner.SetKeys(Keys("k k i k j u j d d e d f r f"));
  runner.Start();
  const Real b0 = TheMark(runner.DrawFrame(1), Red, 0.2).y, c0 = TheMark(runner.DrawFrame(1), Green, 0.2).y;
  const Real expected_b[] = {0, 0.1, 0.2, 0.2, 0.4, 0.2, 0.2, 0.1};
  for (int k = 1; k <= 8; ++k)
    EXPECT_NEAR(TheMark(runner.DrawFrame(k), Red, 0.2).y - b0, expected_b[k - 1], 1e-12) << "frame " << k;
  // d d: C up 0.2; e: step 0.2; d: up 0.2; f: down 0.2; r: step 0.1; f: down 0.1
  const Real expected_c[] = {0, 0.1, 0.2, 0.2, 0.4, 0.2, 0.2, 0.1};
  for (int k = 8; k <= 15; ++k)
    EXPECT_NEAR(TheMark(runner.DrawFrame(k), Green, 0.2).y - c0, expected_c[k - 8], 1e-12) << "frame " << k;
}

TEST(Window, AMechanismThatCannotCloseKeepsItsLastValidPosition) {
  SceneRunner runner = Runner("window");
  runner.SetKeys(std::vector<int>(60, 'd'));  // C up and up: A–D–C can stretch only to AD + CD = 4.4
  runner.Start();
  Real last = -1;
  bool blocked = false;
  for (int k = 1; k <= 60; ++k) {
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, "window");
    const Real c = TheMark(frame, Green, 0.2).y;
    EXPECT_LE(c, 4.4 + 1e-9) << "C beyond the reach of the arms";
    if (HasText(frame, "won't move")) {
      blocked = true;
      EXPECT_NEAR(c, last, 1e-12) << "blocked: C stays where it was";
    }
    last = c;
  }
  EXPECT_TRUE(blocked);
  EXPECT_GT(last, 4.3);
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The centres of the white half discs that end the cross's four slots (radius 0.35).
std::vector<P2d> SlotEnds(const Frame& frame) { return Marks(frame, PureWhite, 0.35); }

TEST(MaltesianGear, TheDrawnCrossStandsStillThreeQuartersOfATurnAndThePinDrivesItInTheLast) {
  SceneRunner runner = Runner("maltesian_gear");
  runner.Start();
  std::vector<P2d> previous = SlotEnds(runner.DrawFrame(1));
  ASSERT_EQ(previous.size(), 4u);
  const Real start = std::atan2(previous[0].y, previous[0].x);
  int still = 0;
  for (int k = 2; k <= 361; ++k) {  // 1° of the crank a frame
    const Frame& frame = runner.DrawFrame(k);
    const std::vector<P2d> ends = SlotEnds(frame);
    ASSERT_EQ(ends.size(), 4u);
    if (ends[0].IsNear(previous[0], 1e-12)) {
      ++still;
    } else {
      // moving: the pin (dark blue disc of radius 0.35) lies on the axis of one slot
      const P2d pin = TheMark(frame, DarkBlue, 0.35);
      Real best = 1e9;
      for (const P2d& e : ends) best = std::min(best, std::fabs(Cross(e - Origin2d, pin - Origin2d)) / e.Distance(Origin2d));
      EXPECT_NEAR(best, 0, 1e-9) << "frame " << k;
    }
    previous = ends;
  }
  EXPECT_NEAR(still, 270, 1);
  const Real end = std::atan2(previous[0].y, previous[0].x);
  EXPECT_NEAR(std::remainder(Deg(end - start) + 90, 360), 0, 1e-9) << "a quarter turn clockwise";
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The length of the rope: the black polylines and arcs of weight THICK.
Real RopeLength(const Frame& frame) {
  Real length = 0;
  for (const auto& item : frame.items) {
    if (const auto* l = std::get_if<Polyline>(&item))
      if (l->style.color == Black && l->style.weight == static_cast<float>(THICK))
        for (std::size_t i = 0; i + 1 < l->points.size(); ++i) length += l->points[i].Distance(l->points[i + 1]);
    if (const auto* a = std::get_if<CircleArc>(&item))
      if (!a->filled && a->style.color == Black && a->style.weight == static_cast<float>(THICK))
        length += a->radius * std::fabs(a->sweep);
  }
  return length;
}

// The top of the load: the highest point of the brown filled polygon.
Real LoadTop(const Frame& frame) {
  Real top = -1e9;
  int loads = 0;
  for (const auto& item : frame.items)
    if (const auto* f = std::get_if<FilledPolygon>(&item))
      if (f->style.color == Brown) {
        ++loads;
        for (const P3d& p : f->loops.at(0)) top = std::max(top, p.y);
      }
  EXPECT_EQ(loads, 1);
  return top;
}

void ExpectLiftIsPullOver(const std::string& scene, Real ratio) {
  SceneRunner runner = Runner(scene);
  runner.Start();
  const Frame& first = runner.DrawFrame(1);
  const Real rope = RopeLength(first), load0 = LoadTop(first), d0 = TheMark(first, Red, 0.2).y;
  ASSERT_GT(rope, 10);
  Real largest_pull = 0;
  for (int k = 2; k <= 300; k += 7) {
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, scene);
    EXPECT_NEAR(RopeLength(frame), rope, 1e-9 * rope) << scene << " frame " << k << ": the rope keeps its length";
    const Real pull = d0 - TheMark(frame, Red, 0.2).y, lift = LoadTop(frame) - load0;
    EXPECT_NEAR(lift, ratio * pull, 1e-9) << scene << " frame " << k;
    largest_pull = std::max(largest_pull, std::fabs(pull));
  }
  EXPECT_GT(largest_pull, 1) << scene << ": the hand really pulls";
}

TEST(PulleyBlock1, PullingTheRopeLiftsTheLoadByHalfThePulledLength) { ExpectLiftIsPullOver("pulley_block1", 0.5); }

TEST(PulleyBlock2, FourLoosePulleysLiftTheLoadBy1Over2ToThe4OfThePulledLength) {
  ExpectLiftIsPullOver("pulley_block2", 1.0 / 16);
}

}  // namespace
}  // namespace og

namespace og {
namespace {

TEST(RollingSnail, TheSpiralStandsOnATreadAtTheDistanceItHasRolled) {
  SceneRunner runner = Runner("rolling_snail");
  runner.Start();
  // treads at the heights of the dark gray THICK segments that are horizontal
  int up = 0, down = 0;
  Real last_x = -1e9;
  for (int k = 1; k <= 600; k += 3) {
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, "rolling_snail");
    const P2d contact = TheMark(frame, Blue, 0.12);
    bool on_tread = false;
    Real x1 = 0;
    for (const auto& item : frame.items)
      if (const auto* l = std::get_if<Polyline>(&item))
        if (l->style.color == DarkGray && l->points.size() == 2 && l->points[0].y == l->points[1].y &&
            std::fabs(contact.y - l->points[0].y) < 1e-9 && contact.x >= l->points[0].x - 1e-9 &&
            contact.x <= l->points[1].x + 1e-9) {
          on_tread = true;
          x1 = l->points[0].x;
        }
    ASSERT_TRUE(on_tread) << "frame " << k;
    // (No check that the wheel stays out of the stair: with the handbook's leaning risers the wheel
    // sweeps through the tip of each overhang by up to 1 % of a step just before and after it
    // changes treads — the design's own imperfection.)
    // the point of contact is as far from the tread's start as the spiral arc rolled so far: the
    // scene rolls 0.07 a frame, up three treads of 7 and down again
    const int step = (k - 1) % 600;
    const Real rolled = step <= 300 ? 0.07 * step : 0.07 * (600 - step);
    EXPECT_NEAR(std::remainder(contact.x - x1 - rolled, 7), 0, 1e-6) << "frame " << k;
    (contact.x > last_x ? up : down)++;
    last_x = contact.x;
  }
  EXPECT_GT(up, 50);
  EXPECT_GT(down, 30) << "at the top it rolls back down";
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The reflecting ellipse of the wavefront scene (semi-axes 7 and 5, the arc from −100° to 100°).
class WaveEllipse : public ParamCurve2d {
 public:
  P2d CurvePoint(Real u) override { return P2d(7 * std::cos(u), 5 * std::sin(u)); }
};

Real DistanceToChain(const std::vector<P2d>& chain, const P2d& p) {
  Real best = 1e9;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const V2d ab = chain[i + 1] - chain[i];
    const Real t = std::clamp((p - chain[i]) * ab / std::max(ab.SquaredLength(), 1e-300), 0.0, 1.0);
    best = std::min(best, p.Distance(chain[i] + t * ab));
  }
  return best;
}

TEST(Wavefront, ReflectedFrontsAreOffsetsOfTheOrthonomic) {
  WaveEllipse c;
  c.Def(Black, 100, Arc(-100), Arc(100));
  const P2d E(-std::sqrt(24.0), 0);
  L2d orthonomic;
  orthonomic.Def(Black, 6000);
  c.GetOrtho(E, Arc(-100), Arc(100), orthonomic);
  SceneRunner runner = Runner("wavefront");
  runner.Start();
  int partly = 0, wholly = 0;
  for (int k : {40, 120, 250, 299}) {
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, "wavefront");
    for (const auto& item : frame.items) {
      const auto* front = std::get_if<Polyline>(&item);
      if (!front || front->style.color != Blue || front->points.size() != 240) continue;
      // the time t of the front: the distance from E of its points not yet reflected (the others
      // are nearer to E)
      Real t = 0;
      for (const P3d& p : front->points) t = std::max(t, p.XY().Distance(E));
      std::vector<Real> offsets;
      int direct = 0;
      for (const P3d& p : front->points) {
        if (std::fabs(p.XY().Distance(E) - t) < 1e-9) {
          ++direct;
        } else {
          offsets.push_back(DistanceToChain(orthonomic.Points(), p.XY()));
        }
      }
      if (offsets.size() < 10) continue;
      const auto [lo, hi] = std::minmax_element(offsets.begin(), offsets.end());
      EXPECT_LT(*hi - *lo, 1e-4) << "frame " << k << ": all reflected points at one distance from o";
      if (direct >= 3) {
        ++partly;
        EXPECT_NEAR(*lo, t, 1e-4) << "frame " << k << ": at the distance the wave has travelled";
      } else {
        ++wholly;
      }
    }
  }
  EXPECT_GT(partly, 10);
  EXPECT_GT(wholly, 3);
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The one segment of a colour and weight in the frame.
std::pair<P2d, P2d> TheSegment(const Frame& frame, const Color& col, Real weight) {
  std::vector<std::pair<P2d, P2d>> found;
  for (const auto& item : frame.items)
    if (const auto* l = std::get_if<Polyline>(&item))
      if (l->style.color == col && l->style.weight == static_cast<float>(weight) && l->points.size() == 2)
        found.emplace_back(l->points[0].XY(), l->points[1].XY());
  EXPECT_EQ(found.size(), 1u);
  if (found.empty()) throw Error("no segment");
  return found[0];
}

TEST(CatsAndDog, TheAttractorIsATrochoidAndTheDogEndsUpOnIt) {
  for (std::uint64_t seed : {1u, 2u, 3u, 20260101u}) {
    SetRandomSeed(seed);
    SceneRunner runner = Runner("cats_and_dog2");
    runner.Start();
    // the two rods of the trochoid: the cats' rods M2C2 and M1C1 translated to O and to its end
    Real len1 = -1, len2 = -1, turn1 = 0, turn2 = 0;
    V2d last1, last2;
    for (int k = 1; k <= 600; ++k) {
      const Frame& frame = runner.DrawFrame(k);
      const auto [o, c2s] = TheSegment(frame, DarkGreen, MEDIUM);
      const auto [c2s_again, c1s] = TheSegment(frame, DarkBlue, MEDIUM);
      ASSERT_TRUE(c2s.IsNear(c2s_again, 1e-12));
      const V2d rod1 = c2s - o, rod2 = c1s - c2s;
      const auto cats = Marks(frame, Blue, 0.15), cats2 = Marks(frame, Green, 0.15);
      ASSERT_EQ(cats.size(), 1u);
      ASSERT_EQ(cats2.size(), 1u);
      const P2d M = TheMark(frame, Magenta, 0.14);
      // the end of the generation is the cats' midpoint
      EXPECT_TRUE(M.IsNear(0.5 * (cats[0] + cats2[0]), 1e-12)) << "seed " << seed << " frame " << k;
      EXPECT_TRUE(M.IsNear(o + 0.5 * (rod1 + rod2), 1e-12));
      if (len1 < 0) {
        len1 = rod1.Length();
        len2 = rod2.Length();
      } else {
        // rods of constant length turning with constant angular speed: M runs on a trochoid
        EXPECT_NEAR(rod1.Length(), len1, 1e-9);
        EXPECT_NEAR(rod2.Length(), len2, 1e-9);
        const Real a1 = Angle(last1, rod1), a2 = Angle(last2, rod2);
        if (k == 2) {
          turn1 = a1;
          turn2 = a2;
        }
        EXPECT_NEAR(a1, turn1, 1e-9) << "seed " << seed << " frame " << k;
        EXPECT_NEAR(a2, turn2, 1e-9);
      }
      last1 = rod1;
      last2 = rod2;
      if (k > 450) {
        EXPECT_TRUE(TheMark(frame, Red, 0.15).IsNear(M, 1e-9)) << "seed " << seed << ": the dog sits on M";
      }
    }
    EXPECT_GT(std::fabs(turn1), 0.5);
  }
  SetRandomSeed(20260101);
}

TEST(RandomScenes, AreReproducibleFromTheSeedAndDifferForAnother) {
  auto frame_at = [](const char* scene, std::uint64_t seed, int k) {
    SetRandomSeed(seed);
    SceneRunner runner = Runner(scene);
    runner.Start();
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, scene);
    return FrameToJson(frame);
  };
  for (const char* scene : {"cats_and_dog1", "cats_and_dog2", "rabbit_and_dogs", "comets_fate"}) {
    const std::string a = frame_at(scene, 7, 150);
    EXPECT_EQ(a, frame_at(scene, 7, 150)) << scene;
    EXPECT_NE(a, frame_at(scene, 8, 150)) << scene;
  }
  SetRandomSeed(20260101);
}

TEST(RabbitAndDogs, TheHuntEndsCaughtOrSafeAndThenStops) {
  int endings = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SetRandomSeed(seed);
    SceneRunner runner = Runner("rabbit_and_dogs");
    runner.Start();
    std::string ending;
    for (const auto& item : runner.DrawFrame(400).items)
      if (const auto* t = std::get_if<Text>(&item))
        if (t->text == "HIT" || t->text == "SAFE") ending = t->text;
    ASSERT_FALSE(ending.empty()) << "seed " << seed << ": the hunt is over after 400 frames";
    ++endings;
    // over: the rabbit (a disc of radius 0.4 when hit, 0.3 when safe) no longer moves
    const Real r = ending == "HIT" ? 0.4 : 0.3;
    const Color col = ending == "HIT" ? Red : Green;
    std::vector<P2d> a = Marks(runner.DrawFrame(410), col, r), b = Marks(runner.DrawFrame(440), col, r);
    if (ending == "HIT") {
      // it blinks: shown in frames with FrameNum % 20 < 10
      a = Marks(runner.DrawFrame(401), col, r);
      b = Marks(runner.DrawFrame(441), col, r);
    }
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0], b[0]);
  }
  EXPECT_EQ(endings, 6);
  SetRandomSeed(20260101);
}

TEST(CatsAndDog, ThePicturesAreOnTheAnimals) {
  SceneRunner runner = Runner("cats_and_dog1");
  runner.Start();
  const Frame& frame = runner.DrawFrame(50);
  std::vector<const PixelImage*> images;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<PixelImage>(&item)) images.push_back(m);
  ASSERT_EQ(images.size(), 3u) << "two cats and a dog";
  const P2d dog = TheMark(frame, Red, 0.15);
  const PixelImage& d = *images[2];
  EXPECT_NEAR(0.5 * (d.x1 + d.x2), dog.x, 1e-9);
  EXPECT_NEAR(d.y1, dog.y, 1e-9);
  EXPECT_FALSE(d.IsOpaque()) << "a silhouette on a transparent ground";
  EXPECT_EQ(images[0]->rgba, images[1]->rgba) << "one picture shared by both cats";
}

}  // namespace
}  // namespace og

namespace og {
namespace {

TEST(Perspectograph, NRunsOnAFigurePerspectiveToTheOneOfM) {
  SceneRunner runner = Runner("perspectograph");
  runner.Start();
  // corresponding points M (red) and N (magenta) of the linkage, over the whole animation
  std::vector<std::pair<P2d, P2d>> pairs;
  for (int k = 1; k <= 320; k += 7) {
    const Frame& frame = runner.DrawFrame(k);
    ExpectFinite(frame, "perspectograph");
    const auto m = Marks(frame, Red, 0.18), n = Marks(frame, Magenta, 0.2);
    if (m.size() != 1 || n.size() != 1) continue;  // an invalid position draws nothing
    pairs.emplace_back(m[0], n[0]);
  }
  ASSERT_GT(pairs.size(), 30u);
  // one collineation takes every M to its N: the homography fitted to all pairs (by the null
  // vector of the direct linear transform) leaves no residue
  std::vector<std::vector<Real>> rows;
  for (const auto& [m, n] : pairs) {
    rows.push_back({m.x, m.y, 1, 0, 0, 0, -n.x * m.x, -n.x * m.y, -n.x});
    rows.push_back({0, 0, 0, m.x, m.y, 1, -n.y * m.x, -n.y * m.y, -n.y});
  }
  const NullVectorResult h = NullVector(rows);
  EXPECT_LT(h.smallest, 1e-12);
  EXPECT_GT(h.next, 1e-6) << "the collineation is unique";
  for (const auto& [m, n] : pairs) {
    const Real w = h.x[6] * m.x + h.x[7] * m.y + h.x[8];
    const P2d image((h.x[0] * m.x + h.x[1] * m.y + h.x[2]) / w, (h.x[3] * m.x + h.x[4] * m.y + h.x[5]) / w);
    EXPECT_LT(image.Distance(n), 1e-8) << "M " << m.x << ", " << m.y;
  }
  // and it is no similarity: the figure F' is a perspective, not a scaled copy, of F
  EXPECT_GT(std::fabs(h.x[6]) + std::fabs(h.x[7]), 1e-3 * std::fabs(h.x[8]));
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The angle (degrees) turned by `now` against `before` about the centre c.
Real TurnAbout(const P2d& c, const P2d& before, const P2d& now) { return Angle(before - c, now - c); }

// Figures 2.21, 2.22: the cats' angular speeds have a characteristic ratio far from 1 : 1 (else M
// only turns on a circle and the dog's path is a spiral, no trochoid), with any seed.
TEST(CatsAndDog, TheCatsRunAtSpeedsOfADistinctRatio) {
  for (const char* scene : {"cats_and_dog1", "cats_and_dog2"})
    for (std::uint64_t seed : {20260101u, 1u, 2u, 3u, 4u, 5u}) {
      SetRandomSeed(seed);
      SceneRunner runner = Runner(scene);
      runner.Start();
      const Frame& first = runner.DrawFrame(1);
      const P2d m1 = TheMark(first, Blue, 0.12), m2 = TheMark(first, Green, 0.12);
      const P2d c1 = TheMark(first, Blue, 0.15), c2 = TheMark(first, Green, 0.15);
      const Frame& second = runner.DrawFrame(2);
      const Real ratio = TurnAbout(m2, c2, TheMark(second, Green, 0.15)) / TurnAbout(m1, c1, TheMark(second, Blue, 0.15));
      bool characteristic = false;
      for (Real r : {1.5, 2.0, 3.0}) characteristic = characteristic || std::fabs(std::fabs(ratio) - r) < 1e-9;
      EXPECT_TRUE(characteristic) << scene << " seed " << seed << ": ratio " << ratio;
    }
  SetRandomSeed(20260101);
}

// With the default seed the dog of cats_and_dog1 ends up running on the trochoid of M.
TEST(CatsAndDog, TheDogSettlesOnTheTrochoid) {
  SceneRunner runner = Runner("cats_and_dog1");
  runner.Start();
  for (int k = 300; k <= 600; k += 10) {
    const Frame& frame = runner.DrawFrame(k);
    const P2d m = 0.5 * (TheMark(frame, Blue, 0.15) + TheMark(frame, Green, 0.15));
    EXPECT_LT(TheMark(frame, Red, 0.15).Distance(m), 0.3) << "frame " << k;
  }
}

// cats_and_dog2's subject, the trochoid of M, is drawn over the dog's path.
TEST(CatsAndDog, TheTrochoidIsDrawnOverTheDogsPath) {
  SceneRunner runner = Runner("cats_and_dog2");
  runner.Start();
  const Frame& frame = runner.DrawFrame(400);
  long trochoid = -1, dog = -1;
  for (std::size_t i = 0; i < frame.items.size(); ++i)
    if (const auto* l = std::get_if<Polyline>(&frame.items[i])) {
      if (l->style.color == Magenta && l->points.size() > 100) trochoid = static_cast<long>(i);
      if (l->style.color == Red && l->points.size() > 100) dog = static_cast<long>(i);
    }
  ASSERT_GE(dog, 0);
  EXPECT_GT(trochoid, dog);
}

// Figure 2.24: a body is drawn as large as the region in which the comet crashes into it, so the
// comet never passes through a drawn planet or the sun before it crashes.
TEST(CometsFate, TheCometCrashesWhereItReachesABody) {
  for (std::uint64_t seed : {20260101u, 1u, 2u, 3u}) {
    SetRandomSeed(seed);
    SceneRunner runner = Runner("comets_fate");
    runner.Start();
    for (int k = 1; k <= 600; ++k) {
      const Frame& frame = runner.DrawFrame(k);
      if (HasText(frame, "crashed")) break;
      const P2d comet = TheMark(frame, Black, 0.15);
      for (const auto& item : frame.items)
        if (const auto* a = std::get_if<CircleArc>(&item))
          if (a->filled && (a->style.color == Blue || a->style.color == Orange)) {
            ASSERT_GT(comet.Distance(a->center), a->radius) << "seed " << seed << " frame " << k;
          }
    }
  }
  SetRandomSeed(20260101);
}

// The default hunt ends within the scene's frames, so that the animation shows it to its end.
TEST(RabbitAndDogs, TheDefaultHuntEndsWithinTheScenesFrames) {
  SceneRunner runner = Runner("rabbit_and_dogs");
  runner.Start();
  const int frames = runner.Info().frames;
  const Frame& frame = runner.DrawFrame(frames - 20);
  EXPECT_TRUE(HasLabel(frame, "HIT") || HasLabel(frame, "SAFE"));
}

// The wave fronts are there from the first frame, the gallery's picture.
TEST(Wavefront, TheFirstFrameShowsTheFronts) {
  SceneRunner runner = Runner("wavefront");
  runner.Start();
  int fronts = 0;
  for (const auto& item : runner.DrawFrame(1).items)
    if (const auto* l = std::get_if<Polyline>(&item)) fronts += l->style.color == Blue && l->points.size() == 240;
  EXPECT_GE(fronts, 17);
}

// The names the text gives the points.
TEST(Mechanisms, ThePointsTheTextNamesAreLabelled) {
  const std::vector<std::pair<const char*, std::vector<const char*>>> scenes = {
      {"fourbar", {"L", "A", "B", "M"}},
      {"pulley_block1", {"D", "M1", "M2", "S", "F"}},
      {"perspectograph", {"M", "N", "O1", "O2", "P1", "P2", "R1", "R2", "s", "F", "F'"}}};
  for (const auto& [scene, names] : scenes) {
    SceneRunner runner = Runner(scene);
    runner.Start();
    const Frame& frame = runner.DrawFrame(1);
    for (const char* name : names) EXPECT_TRUE(HasLabel(frame, name)) << scene << ": " << name;
  }
}

// Figure 2.27: the linkage is the rhombus mechanism — R1R2 = P1P2, the rhombi's sides all of the
// one length, and r2's sides at R2 normal to r1's.
TEST(Perspectograph, TheRhombiAreJointedAsInFigure227) {
  SceneRunner runner = Runner("perspectograph");
  runner.Start();
  for (int k : {1, 100, 200}) {
    const Frame& frame = runner.DrawFrame(k);
    const auto sides = Segments(frame, Black, static_cast<float>(THICK));
    ASSERT_EQ(sides.size(), 8u);
    for (const auto& [a, b] : sides) EXPECT_NEAR(a.Distance(b), 0.9 * 3.5, 1e-9) << "frame " << k;
    const auto sliders = Segments(frame, DarkBlue, static_cast<float>(VERY_THICK));
    ASSERT_EQ(sliders.size(), 2u);
    EXPECT_NEAR(sliders[0].first.Distance(sliders[1].first), sliders[0].second.Distance(sliders[1].second), 1e-9);
    // r1 = R1 V R2 W and r2 = R2 V2 N W2: the sides at R2 = sliders[1].second
    const P2d r2 = sliders[1].second;
    std::vector<V2d> at_r2;
    for (const auto& [a, b] : sides) {
      if (a.IsNear(r2, 1e-9)) at_r2.push_back(b - a);
      if (b.IsNear(r2, 1e-9)) at_r2.push_back(a - b);
    }
    ASSERT_EQ(at_r2.size(), 4u);
    int normal = 0;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < i; ++j) normal += std::fabs(at_r2[i] * at_r2[j]) < 1e-9;
    EXPECT_GE(normal, 2) << "frame " << k;
  }
}

}  // namespace
}  // namespace og
