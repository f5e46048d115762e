// The self-locking worm gear (bench/plant/worm_gear.h, models/README.md "Worm gear"): the
// friction law on its own, then lifting, holding and lowering on the MuJoCo plant against
// the motor equation.
#include "bench/plant/worm_gear.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "bench/plant/mujoco_model.h"
#include "bench/plant/plant.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Joint-side motor figures of models/eod3.xml (models/README.md).
constexpr double kStall = 400.0;  // N m at 12 V
// N^2 K_t K_e / R = 400 K_t^2 / R with K_t = 12 / 2 pi, R = 12 K_t / 20: 1273.24 N m s/rad.
double EmfDamping() {
  const double kt = 12.0 / (2.0 * std::numbers::pi), r = 12.0 * kt / 20.0;
  return 400.0 * kt * kt / r;
}
constexpr double kDamping = 8.0;              // N^2 B_m
constexpr double kDrag = 20.0;                // N m
constexpr double kNoLoadSpeed = 18.0 * kDeg;  // rad/s, omega_0 at the joint (no B_m, no drag)

// --- The friction law alone -------------------------------------------------------------

// One joint in the rigid 1-DOF picture of worm_gear.h, solved for the sliding acceleration a
// given the bound F; returns the mesh torque and checks the law that F must satisfy.
struct Mesh {
  double a, tau_w, tau_mesh;
};
Mesh Solve(double drive, double load, double rotor, double link, double d, double bound) {
  const double a = (drive - bound * d - load) / (rotor + link);
  return {a, drive - rotor * a, link * a + load};
}

TEST(WormGearLaw, IdealGearIsJustTheDrag) {
  const WormGear gear{1.0, kDrag};
  for (double x : {-500.0, -20.0, 0.0, 3.0, 50.0, 400.0}) {
    for (double share : {0.05, 0.25, 0.6}) EXPECT_DOUBLE_EQ(gear.FrictionBound(x, share), kDrag);
  }
  EXPECT_DOUBLE_EQ(gear.BackEfficiency(), 1.0);
}

TEST(WormGearLaw, EachBranchSatisfiesItsDefinitionWithTheSameStepsAcceleration) {
  const double rotor = 20.0;
  for (double eta : {0.9, 0.6, 0.5, 0.4, 0.3}) {
    const WormGear gear{eta, kDrag};
    for (double link : {0.5, 2.0, 6.7}) {
      const double share = gear.MeshShare(link, rotor);
      ASSERT_NEAR(share, link / (link + rotor), 1e-15) << "no jam here";
      for (double drive : {-400.0, -150.0, -30.0, 0.0, 10.0, 80.0, 250.0, 400.0}) {
        for (double load : {-107.0, -40.0, 0.0, 15.0, 60.0, 107.0}) {
          for (double d : {1.0, -1.0}) {
            const double free_mesh = share * drive + (1.0 - share) * load;
            const double bound = gear.FrictionBound(d * free_mesh, share);
            const Mesh m = Solve(drive, load, rotor, link, d, bound);
            if (m.tau_mesh * d > 1e-9) {  // driving: the link gets eta tau_w - drag
              EXPECT_NEAR(m.tau_mesh, eta * m.tau_w - kDrag * d, 1e-9)
                  << eta << " " << drive << " " << load;
            } else if (m.tau_mesh * d < -1e-9) {  // back-driving: loss (1 - eta_b) |tau_mesh|
              EXPECT_NEAR(bound, kDrag + (1.0 - gear.BackEfficiency()) * std::abs(m.tau_mesh), 1e-9)
                  << eta << " " << drive << " " << load;
            } else {  // the mesh carries nothing: F = x / r_l, between drag and drag / eta
              EXPECT_GE(bound, kDrag - 1e-9);
              EXPECT_LE(bound, kDrag / eta + 1e-9);
            }
          }
        }
      }
    }
  }
}

TEST(WormGearLaw, FrictionIsContinuousAcrossTheBranches) {
  for (double eta : {0.8, 0.45, 0.3}) {
    const WormGear gear{eta, kDrag};
    const double share = 0.2;
    for (double edge : {share * kDrag, share * kDrag / eta}) {
      const double below = gear.FrictionBound(edge - 1e-9, share);
      const double above = gear.FrictionBound(edge + 1e-9, share);
      EXPECT_NEAR(below, above, 1e-6) << "eta " << eta << " at x = " << edge;
    }
  }
}

TEST(WormGearLaw, SelfLockingGearOutholdsAnyLoadThatBackDrivesIt) {
  // At rest, eta <= 0.5: a load L that would turn the worm meets F >= L (MuJoCo holds).
  for (double eta : {0.5, 0.45, 0.3}) {
    const WormGear gear{eta, kDrag};
    EXPECT_TRUE(gear.SelfLocking());
    EXPECT_LE(gear.BackEfficiency(), 0.0);
    for (double load : {5.0, 50.0, 107.0, 300.0}) {
      // Motor off, the load pulls towards -: d = -1, drive 0.
      const double share = gear.MeshShare(6.7, 20.0);
      const double free_mesh = (1.0 - share) * load;
      EXPECT_GE(gear.FrictionBound(-free_mesh, share), load) << eta << " " << load;
    }
  }
  EXPECT_FALSE((WormGear{0.6, kDrag}).SelfLocking());
}

TEST(WormGearLaw, JamIsCappedSoTheBoundStaysFinite) {
  // eta = 0.2 (k = 4) with a link as heavy as the rotor: 1 - k r_l = -1 without the cap.
  const WormGear gear{0.2, kDrag};
  const double share = gear.MeshShare(20.0, 20.0);
  EXPECT_NEAR(1.0 - 4.0 * share, WormGear::kJamMargin, 1e-12);
  EXPECT_TRUE(std::isfinite(gear.FrictionBound(-300.0, share)));
  EXPECT_GT(gear.FrictionBound(-300.0, share), 300.0);
}

// --- On the MuJoCo plant ----------------------------------------------------------------

PlantEffects Worm(double eta) {
  PlantEffects e;
  e.worm_efficiency = Vec3::Constant(eta);
  return e;
}

// Runs the plant at a held voltage; calls `each(plant)` after every step.
template <typename Each>
void Hold(Plant& plant, const Vec3& u, double seconds, Each each) {
  plant.Command(u);
  const long long steps = std::llround(seconds / plant.timestep());
  for (long long k = 0; k < steps; ++k) {
    plant.Step();
    ASSERT_EQ(plant.FailureReason(), "");
    each(plant);
  }
}

// Gravity torque on q2 with every link horizontal: 9.81 (6 0.15 + 6 0.5 + m 0.7) N m.
double HorizontalGravityQ2(double payload) { return 9.81 * (6 * 0.15 + 6 * 0.5 + payload * 0.7); }

TEST(WormGearPlant, LiftingAStaticLoadAtTwelveVoltsRunsAtTheMotorEquationsSpeed) {
  // q1 turns about the vertical: no gravity, so a constant torque pulse is a static load L.
  // The link receives eta tau_w - drag = L with tau_w = 400 - (1273.24 + 8) w at 12 V:
  //   w = (400 - (L + drag) / eta) / (N^2 K_t K_e / R + N^2 B_m).
  ModelPtr model = LoadModel(testing::ModelPath());
  for (double eta : {1.0, 0.8, 0.5, 0.4, 0.3}) {
    for (double load : {0.0, 30.0, 60.0}) {
      PlantEffects effects = Worm(eta);
      effects.disturbances.push_back({0, 0.0, 10.0, -load});
      Plant plant(*model, 0.0, 0.001, effects);
      plant.Reset(Vec3(0, 90 * kDeg, 90 * kDeg));
      Hold(plant, Vec3(12, 0, 0), 3.0, [](const Plant&) {});
      const double expected = (kStall - (load + kDrag) / eta) / (EmfDamping() + kDamping);
      EXPECT_NEAR(plant.qdot()[0], expected, 0.02 * expected) << "eta " << eta << " L " << load;
      std::printf("lift eta %.1f L %4.0f: %.4f deg/s, predicted %.4f\n", eta, load,
                  plant.qdot()[0] / kDeg, expected / kDeg);
    }
  }
}

TEST(WormGearPlant, LiftingThePayloadThroughHorizontalMatchesTheMotorEquation) {
  // q2 lifts the horizontal arm with 10 kg (107 N m) at 12 V; at the horizontal the load is
  // at its maximum and changes slowest, so the speed there is the static one.
  ModelPtr model = LoadModel(testing::ModelPath());
  const double eta = 0.4, load = HorizontalGravityQ2(10.0);
  Plant plant(*model, 10.0, 0.001, Worm(eta));
  plant.Reset(Vec3(0, -6 * kDeg, 0));
  double at_horizontal = 0.0;
  double before = plant.q()[1];
  Hold(plant, Vec3(0, 12, 0), 3.0, [&](const Plant& p) {
    if (before < 0.0 && p.q()[1] >= 0.0) at_horizontal = p.qdot()[1];
    before = p.q()[1];
  });
  const double expected = (kStall - (load + kDrag) / eta) / (EmfDamping() + kDamping);
  EXPECT_NEAR(at_horizontal, expected, 0.02 * expected);
  std::printf("lift payload through horizontal: %.4f deg/s, predicted %.4f\n", at_horizontal / kDeg,
              expected / kDeg);
}

TEST(WormGearPlant, SelfLockingGearHoldsTheHorizontalArmWithPayloadAtZeroVolts) {
  // 107 N m on q2 and 51 N m on q3, far above the 20 N m drag: the ideal gear lets it sink
  // (plant_physics_test.cc); eta < 0.5 holds it. MuJoCo's friction constraint is soft, so it
  // creeps, at a rate set by the constraint's regularization, not by eta.
  ModelPtr model = LoadModel(testing::ModelPath());
  for (double eta : {0.49, 0.4, 0.3}) {
    Plant plant(*model, 10.0, 0.001, Worm(eta));
    const Vec3 q0 = Vec3::Zero();
    plant.Reset(q0);
    Hold(plant, Vec3::Zero(), 10.0, [](const Plant&) {});
    const Vec3 creep = (plant.q() - q0) / 10.0;
    for (int i = 0; i < kJoints; ++i) {
      EXPECT_LT(std::abs(creep[i]), 0.01 * kDeg) << "eta " << eta << " q" << i + 1;
    }
    std::printf("creep eta %.2f: %.5f %.5f %.5f deg/s\n", eta, creep[0] / kDeg, creep[1] / kDeg,
                creep[2] / kDeg);
  }
}

TEST(WormGearPlant, BackDrivableGearLetsTheArmSinkAtTheBackEfficiencysRate) {
  // eta = 0.6: eta_b = 2 - 1/0.6 = 1/3. The shorted motor brakes what the load passes back:
  //   (eta_b G - drag) = (N^2 K_t K_e / R + N^2 B_m) w.
  ModelPtr model = LoadModel(testing::ModelPath());
  const double eta = 0.6, eta_b = 2.0 - 1.0 / eta, load = HorizontalGravityQ2(10.0);
  Plant plant(*model, 10.0, 0.001, Worm(eta));
  plant.Reset(Vec3(0, 4 * kDeg, 0));
  double at_horizontal = 0.0, before = plant.q()[1];
  Hold(plant, Vec3::Zero(), 8.0, [&](const Plant& p) {
    if (before > 0.0 && p.q()[1] <= 0.0) at_horizontal = p.qdot()[1];
    before = p.q()[1];
  });
  const double expected = -(eta_b * load - kDrag) / (EmfDamping() + kDamping);
  EXPECT_NEAR(at_horizontal, expected, 0.02 * std::abs(expected));
  std::printf("back-driven, eta 0.6: sinks at %.4f deg/s, predicted %.4f\n", at_horizontal / kDeg,
              expected / kDeg);
}

TEST(WormGearPlant, LoweringAtMinusTwelveVoltsNeverFallsFasterThanNoLoadSpeed) {
  // Self-locking: the motor has to drive the load down against F = drag + (1/eta - 1) G, so
  //   w = (400 + G - drag - (1/eta - 1) G) / 1281.24 < w_0; at the horizontal (G largest)
  // the speed is the static one.
  ModelPtr model = LoadModel(testing::ModelPath());
  for (double eta : {0.49, 0.4, 0.3}) {
    for (double payload : {0.0, 10.0}) {
      Plant plant(*model, payload, 0.001, Worm(eta));
      plant.Reset(Vec3(0, 30 * kDeg, 0));
      double fastest = 0.0, at_horizontal = 0.0, before = plant.q()[1];
      Hold(plant, Vec3(0, -12, 0), 4.0, [&](const Plant& p) {
        fastest = std::max(fastest, std::abs(p.qdot()[1]));
        if (before > 0.0 && p.q()[1] <= 0.0) at_horizontal = -p.qdot()[1];
        before = p.q()[1];
      });
      EXPECT_LE(fastest, 1.05 * kNoLoadSpeed) << "eta " << eta << " payload " << payload;
      const double g = HorizontalGravityQ2(payload);
      const double expected =
          (kStall + g - kDrag - (1.0 / eta - 1.0) * g) / (EmfDamping() + kDamping);
      EXPECT_NEAR(at_horizontal, expected, 0.02 * expected)
          << "eta " << eta << " payload " << payload;
      std::printf(
          "lower eta %.2f payload %2.0f: fastest %.3f deg/s, at horizontal %.3f, predicted %.3f\n",
          eta, payload, fastest / kDeg, at_horizontal / kDeg, expected / kDeg);
    }
  }
}

TEST(WormGearPlant, LowEfficiencyWithAHeavyLoadLowersSmoothly) {
  // Where the rigid Coulomb mesh would jam (1 - k r_l <= 0: eta 0.25 with 20 kg, eta 0.2
  // with 10 kg), the plant still lowers at -12 V, without chattering: the joint's
  // acceleration changes sign a few times, not every step. (Friction computed from the
  // previous step's acceleration instead flips it about 200 times in these 3 s.)
  ModelPtr model = LoadModel(testing::ModelPath());
  for (const auto& [eta, payload] :
       std::vector<std::pair<double, double>>{{0.25, 20.0}, {0.2, 10.0}}) {
    Plant plant(*model, payload, 0.001, Worm(eta));
    plant.Reset(Vec3(0, 20 * kDeg, 0));
    int flips = 0;
    double last = 0.0;
    long long step = 0;
    Hold(plant, Vec3(0, -12, 0), 3.0, [&](const Plant& p) {
      const double a = p.data().qacc[1];
      if (++step > 10 && a * last < 0) ++flips;
      last = a;
    });
    EXPECT_LE(flips, 4) << "eta " << eta;
    EXPECT_LT(plant.q()[1], 16 * kDeg) << "eta " << eta << ": it did move down";
  }
}

TEST(WormGearPlant, IdealEfficiencyGivenExplicitlyChangesNothing) {
  ModelPtr model = LoadModel(testing::ModelPath());
  PlantEffects explicit_off = Worm(1.0);
  explicit_off.drag_nm = Vec3::Constant(20.0);
  Plant a(*model, 10.0, 0.001), b(*model, 10.0, 0.001, explicit_off);
  const Vec3 q0(90 * kDeg, 120 * kDeg, 90 * kDeg);
  a.Reset(q0);
  b.Reset(q0);
  for (int k = 0; k < 3000; ++k) {
    const Vec3 u(12 * std::sin(k * 0.003), -9, 7 * std::cos(k * 0.002));
    a.Command(u);
    b.Command(u);
    a.Step();
    b.Step();
    ASSERT_EQ(a.q(), b.q()) << "step " << k;
    ASSERT_EQ(a.qdot(), b.qdot()) << "step " << k;
  }
}

}  // namespace
}  // namespace eodbench
