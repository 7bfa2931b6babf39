#include "pipeline/waves/wave_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/model_loader.h"
#include "pipeline/common/units.h"
#include "tests/support/model_fixture.h"

namespace smc::waves {
namespace {

constexpr double kRho = 1.9905;
constexpr double kU = 10.1269;

using test_support::Model6kt;

WaveComponent RegularWave(double omega, double amplitude_ft, double phase) {
  return WaveComponent{omega, omega * omega / units::kStandardGravityFtS2, amplitude_ft, phase};
}

WaveFieldOptions Options(double heading_deg) {
  WaveFieldOptions o;
  o.heading_deg = heading_deg;
  o.speed_ft_s = kU;
  return o;
}

// One regular head wave on a uniform cylinder, level: the hand-integrated closed form
//   F_z = C e^{-kz} A int cos(kx + c) dx          = C e^{-kz} A (2/k) sin(kh) cos c
//   M   = -C e^{-kz} A int x cos(kx + c) dx       = C e^{-kz} A sin c 2 (sin(kh)/k^2 - h cos(kh)/k)
//   S   = D e^{-2kz} A L
// with h = L/2, c = (omega + k u) t + phi, C = 2 rho omega^2 a, D = 2 rho g k^2 a^2.
TEST(WavesLoads, RegularHeadWaveOnCylinderMatchesClosedForm) {
  const double L = 300.0, R = 17.0, A = kPi * R * R, h = 0.5 * L, z = 55.0;
  const WaveComponent w = RegularWave(0.7, 3.0, 0.4);
  const WaveField field(HullProfile::Cylinder(L, R), {w}, Options(kHeadSeasDeg), kRho, units::kStandardGravityFtS2);
  const double k = w.wavenumber_per_ft;
  const double C =
      2.0 * kRho * w.omega_rad_s * w.omega_rad_s * w.amplitude_ft * std::exp(-k * z) * A;
  const double D = 2.0 * kRho * units::kStandardGravityFtS2 * k * k * w.amplitude_ft * w.amplitude_ft;
  const double f_env = C * 2.0 / k * std::abs(std::sin(k * h));
  const double m_env = C * 2.0 * std::abs(std::sin(k * h) / (k * k) - h * std::cos(k * h) / k);
  for (double t : {0.0, 1.3, 7.9, 42.0, 555.5}) {
    const double c = (w.omega_rad_s + k * kU) * t + w.phase_rad;
    const double f = C * 2.0 / k * std::sin(k * h) * std::cos(c);
    const double m = C * std::sin(c) * 2.0 * (std::sin(k * h) / (k * k) - h * std::cos(k * h) / k);
    const double s = D * std::exp(-2.0 * k * z) * A * L;
    for (const WaveLoads& l : {field.Loads(t, z, 0.0), field.LoadsByQuadrature(t, z, 0.0)}) {
      EXPECT_NEAR(l.force_down_lb, f, 1e-6 * f_env) << "t " << t;
      EXPECT_NEAR(l.moment_bow_up_lb_ft, m, 1e-6 * m_env) << "t " << t;
      EXPECT_NEAR(l.suction_up_lb / s, 1.0, 1e-6);
      EXPECT_NEAR(l.suction_moment_bow_up_lb_ft, 0.0, 1e-9 * s * L);
    }
  }
}

// The same with pitch: int x^n e^{beta x} over [-h, h], beta = k sin(theta) + i kx.
TEST(WavesLoads, RegularWaveOnPitchedCylinderMatchesClosedForm) {
  using Cx = std::complex<double>;
  const double L = 300.0, R = 17.0, A = kPi * R * R, h = 0.5 * L, z = 60.0;
  const WaveComponent w = RegularWave(0.9, 2.0, 1.1);
  const double k = w.wavenumber_per_ft;
  for (double heading : {kHeadSeasDeg, kBeamSeasDeg, 135.0}) {
    const WaveField field(HullProfile::Cylinder(L, R), {w}, Options(heading), kRho, units::kStandardGravityFtS2);
    const double kx = -k * std::cos(heading * units::kDegToRad);
    for (double theta_deg : {5.0, -12.0}) {
      const double s = std::sin(theta_deg * units::kDegToRad);
      const Cx beta(k * s, kx);
      const Cx i0 = 2.0 * std::sinh(beta * h) / beta;
      const Cx i1 =
          2.0 * h * std::cosh(beta * h) / beta - 2.0 * std::sinh(beta * h) / (beta * beta);
      const double C =
          2.0 * kRho * w.omega_rad_s * w.omega_rad_s * w.amplitude_ft * std::exp(-k * z) * A;
      const double D =
          2.0 * kRho * units::kStandardGravityFtS2 * k * k * w.amplitude_ft * w.amplitude_ft * std::exp(-2.0 * k * z) * A;
      const double b2 = 2.0 * k * s;
      const double j0 = 2.0 * std::sinh(b2 * h) / b2;
      const double j1 = 2.0 * h * std::cosh(b2 * h) / b2 - 2.0 * std::sinh(b2 * h) / (b2 * b2);
      for (double t : {0.0, 3.7, 101.0}) {
        const Cx rot = std::polar(1.0, (w.omega_rad_s + kx * kU) * t + w.phase_rad);
        const double f = C * (rot * i0).real(), m = -C * (rot * i1).real();
        for (const WaveLoads& l : {field.Loads(t, z, theta_deg * units::kDegToRad),
                                   field.LoadsByQuadrature(t, z, theta_deg * units::kDegToRad)}) {
          EXPECT_NEAR(l.force_down_lb, f, 1e-6 * C * std::abs(i0)) << heading << " " << theta_deg;
          EXPECT_NEAR(l.moment_bow_up_lb_ft, m, 1e-6 * C * std::abs(i1))
              << heading << " " << theta_deg;
          EXPECT_NEAR(l.suction_up_lb / (D * j0), 1.0, 1e-6);
          EXPECT_NEAR(l.suction_moment_bow_up_lb_ft / (D * j1), 1.0, 1e-6);
        }
      }
    }
  }
}

// Sign convention: an upward load on a body lying entirely forward of its origin gives a
// negative (upward) heave force and a bow-up moment. Beam wave at phase pi: under a trough the
// fluid accelerates upward.
TEST(WavesLoads, UpwardLoadForwardPitchesBowUp) {
  const HullProfile fwd =
      HullProfile::FromRadius([](double) { return 5.0; }, 0.0, 100.0, {}, "fwd");
  const WaveField field(fwd, {RegularWave(0.8, 2.0, kPi)}, Options(kBeamSeasDeg), kRho, units::kStandardGravityFtS2);
  const WaveLoads l = field.Loads(0.0, 50.0, 0.0);
  EXPECT_LT(l.force_down_lb, 0.0);
  EXPECT_GT(l.moment_bow_up_lb_ft, 0.0);
  EXPECT_NEAR(l.moment_bow_up_lb_ft / -l.force_down_lb, 50.0, 1e-9);  // acts at mid-body
  EXPECT_GT(l.suction_moment_bow_up_lb_ft, 0.0);
}

// Beam seas have one phase along the hull, so about the centre of buoyancy the level moment
// vanishes for a fore-aft symmetric hull (and for any hull, since the origin is the centroid).
TEST(WavesLoads, BeamSeasGiveNoMomentOnASymmetricHull) {
  const std::vector<WaveComponent> sea = RealiseSea(SeaStateByNumber(4), RealisationOptions{}, units::kStandardGravityFtS2);
  const HullProfile cyl = HullProfile::Cylinder(295.0, 17.0);
  const WaveField beam(cyl, sea, Options(kBeamSeasDeg), kRho, units::kStandardGravityFtS2);
  const WaveField head(cyl, sea, Options(kHeadSeasDeg), kRho, units::kStandardGravityFtS2);
  double f_max = 0.0, m_head_max = 0.0, m_beam_max = 0.0;
  for (int i = 0; i < 600; ++i) {
    const WaveLoads b = beam.Loads(0.5 * i, 55.0, 0.0);
    f_max = std::max(f_max, std::abs(b.force_down_lb));
    m_beam_max = std::max(m_beam_max, std::abs(b.moment_bow_up_lb_ft));
    m_head_max = std::max(m_head_max, std::abs(head.Loads(0.5 * i, 55.0, 0.0).moment_bow_up_lb_ft));
  }
  EXPECT_GT(f_max, 1e5);
  EXPECT_LT(m_beam_max, 1e-10 * f_max * 295.0);
  EXPECT_GT(m_head_max, 1e6);

  const WaveField suboff_beam(Model6kt(), SeaStateByNumber(4), [] {
    WaveFieldOptions o;
    o.heading_deg = kBeamSeasDeg;
    return o;
  }());
  const WaveLoads l = suboff_beam.Loads(12.0, 55.0, 0.0);
  EXPECT_LT(std::abs(l.moment_bow_up_lb_ft), 1e-9 * std::abs(l.force_down_lb) * 295.0);
}

// The tabulated (Hermite-interpolated) station integrals agree with direct quadrature to 1e-4
// of the largest value over the record (the loads cross zero, so a pointwise relative error is
// not meaningful for them; the suction is positive and compared pointwise). Pitch up to the
// edge of the table (34.9 deg) and depths from 25 to 90 ft.
TEST(WavesLoads, TableAgreesWithDirectQuadrature) {
  const SuboffModel model = Model6kt();
  double worst = 0.0;
  for (int ss : {3, 4}) {
    for (double heading : {kHeadSeasDeg, kBeamSeasDeg, 150.0}) {
      WaveFieldOptions o;
      o.heading_deg = heading;
      const WaveField field(model, SeaStateByNumber(ss), o);
      for (double theta_deg : {-20.0, -7.3, -0.4, 0.0, 1.05, 3.3, 11.0, 34.9}) {
        for (double z : {25.0, 55.0, 90.0}) {
          std::vector<WaveLoads> tab, quad;
          double f_scale = 0.0, m_scale = 0.0;
          for (double t : {0.0, 2.1, 5.3, 17.7, 33.0, 61.2, 123.4, 299.9}) {
            tab.push_back(field.Loads(t, z, theta_deg * units::kDegToRad));
            quad.push_back(field.LoadsByQuadrature(t, z, theta_deg * units::kDegToRad));
            f_scale = std::max(f_scale, std::abs(quad.back().force_down_lb));
            m_scale = std::max(m_scale, std::abs(quad.back().moment_bow_up_lb_ft));
          }
          // Level in beam seas the moment is zero up to round-off: floor its scale at 1e-6 F L.
          m_scale = std::max(m_scale, 1e-6 * f_scale * field.hull().length_ft());
          for (std::size_t i = 0; i < tab.size(); ++i) {
            const double ef = std::abs(tab[i].force_down_lb - quad[i].force_down_lb) / f_scale;
            const double em =
                std::abs(tab[i].moment_bow_up_lb_ft - quad[i].moment_bow_up_lb_ft) / m_scale;
            const double es = std::abs(tab[i].suction_up_lb / quad[i].suction_up_lb - 1.0);
            worst = std::max({worst, ef, em, es});
            EXPECT_LT(ef, 1e-4) << "SS" << ss << " mu " << heading << " theta " << theta_deg
                                << " z " << z;
            EXPECT_LT(em, 1e-4) << "SS" << ss << " mu " << heading << " theta " << theta_deg
                                << " z " << z;
            EXPECT_LT(es, 1e-4) << "SS" << ss << " mu " << heading << " theta " << theta_deg
                                << " z " << z;
          }
        }
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// The vectorised call (WaveFieldOptions::vectorised_loads: array exp and sincos, fast_math.h)
// equals the straightforward sum of the same interpolated integrals, component by component
// with std::exp, std::cos, std::sin, to 1e-13 of the largest value of each load over the
// record: both sums add the same terms in the same order, and each term differs by a few ulp.
// So does it to the loads of the default (libm) field, whose table was built with libm.
// 64 components, SS3 and SS4, head, beam and oblique seas, depths 0 to 300 ft, pitch up to the
// table's edge, times to 1000 s, with and without the slowly varying second-order force.
TEST(WavesLoads, FastLoadsEqualTheReferenceSum) {
  const SuboffModel model = Model6kt();
  for (int ss : {3, 4}) {
    for (double heading : {kHeadSeasDeg, kBeamSeasDeg, 135.0}) {
      for (bool slowly_varying : {false, true}) {
        WaveFieldOptions o;
        o.heading_deg = heading;
        o.slowly_varying_suction = slowly_varying;
        const WaveField libm(model, SeaStateByNumber(ss), o);
        o.vectorised_loads = true;
        const WaveField field(model, SeaStateByNumber(ss), o);
        std::vector<WaveLoads> fast, ref, plain;
        WaveLoads scale;
        for (int i = 0; i < 400; ++i) {
          const double t = 2.5 * i + 0.0137 * (i % 7);
          const double z = 0.75 * (i % 401);
          const double theta = 34.5 * units::kDegToRad * std::sin(0.37 * i);
          fast.push_back(field.Loads(t, z, theta));
          ref.push_back(field.LoadsReferenceSum(t, z, theta));
          plain.push_back(libm.Loads(t, z, theta));
          const WaveLoads& r = ref.back();
          scale.force_down_lb = std::max(scale.force_down_lb, std::abs(r.force_down_lb));
          scale.moment_bow_up_lb_ft =
              std::max(scale.moment_bow_up_lb_ft, std::abs(r.moment_bow_up_lb_ft));
          scale.suction_up_lb = std::max(scale.suction_up_lb, std::abs(r.suction_up_lb));
          scale.suction_moment_bow_up_lb_ft = std::max(scale.suction_moment_bow_up_lb_ft,
                                                       std::abs(r.suction_moment_bow_up_lb_ft));
        }
        for (std::size_t i = 0; i < fast.size(); ++i) {
          const std::string at = "SS" + std::to_string(ss) + " mu " + std::to_string(heading) +
                                 " call " + std::to_string(i);
          EXPECT_LE(std::abs(fast[i].force_down_lb - ref[i].force_down_lb),
                    1e-13 * scale.force_down_lb) << at;
          EXPECT_LE(std::abs(fast[i].moment_bow_up_lb_ft - ref[i].moment_bow_up_lb_ft),
                    1e-13 * scale.moment_bow_up_lb_ft) << at;
          EXPECT_LE(std::abs(fast[i].suction_up_lb - ref[i].suction_up_lb),
                    1e-13 * scale.suction_up_lb) << at;
          EXPECT_LE(std::abs(fast[i].suction_moment_bow_up_lb_ft -
                             ref[i].suction_moment_bow_up_lb_ft),
                    1e-13 * scale.suction_moment_bow_up_lb_ft) << at;
          EXPECT_EQ(fast[i].suction_fluctuation_up_lb, ref[i].suction_fluctuation_up_lb) << at;
          EXPECT_LE(std::abs(fast[i].force_down_lb - plain[i].force_down_lb),
                    1e-13 * scale.force_down_lb) << at;
          EXPECT_LE(std::abs(fast[i].moment_bow_up_lb_ft - plain[i].moment_bow_up_lb_ft),
                    1e-13 * scale.moment_bow_up_lb_ft) << at;
          EXPECT_LE(std::abs(fast[i].suction_up_lb - plain[i].suction_up_lb),
                    1e-13 * scale.suction_up_lb) << at;
        }
      }
    }
  }
}

// Table blocks are built on first use: the loads do not depend on which calls came first.
TEST(WavesLoads, LoadsDoNotDependOnTheOrderOfCalls) {
  const SuboffModel model = Model6kt();
  for (bool vectorised : {false, true}) {
    WaveFieldOptions o;
    o.vectorised_loads = vectorised;
    const WaveField forward(model, SeaStateByNumber(4), o);
    const WaveField backward(model, SeaStateByNumber(4), o);
    std::vector<double> theta_deg;
    for (int i = 0; i < 60; ++i) theta_deg.push_back(-30.0 + 1.01 * i);
    std::vector<WaveLoads> a, b(theta_deg.size());
    for (double th : theta_deg) a.push_back(forward.Loads(7.0, 40.0, th * units::kDegToRad));
    for (std::size_t i = theta_deg.size(); i-- > 0;)
      b[i] = backward.Loads(7.0, 40.0, theta_deg[i] * units::kDegToRad);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].force_down_lb, b[i].force_down_lb) << theta_deg[i];
      EXPECT_EQ(a[i].moment_bow_up_lb_ft, b[i].moment_bow_up_lb_ft) << theta_deg[i];
      EXPECT_EQ(a[i].suction_up_lb, b[i].suction_up_lb) << theta_deg[i];
      EXPECT_EQ(a[i].suction_moment_bow_up_lb_ft, b[i].suction_moment_bow_up_lb_ft) << theta_deg[i];
    }
  }
}

TEST(WavesLoads, BeyondTheTableTheLoadsAreTheQuadrature) {
  const WaveField field(Model6kt(), SeaStateByNumber(3), WaveFieldOptions{});
  for (double theta_deg : {36.0, -40.0}) {
    const WaveLoads a = field.Loads(3.0, 70.0, theta_deg * units::kDegToRad);
    const WaveLoads b = field.LoadsByQuadrature(3.0, 70.0, theta_deg * units::kDegToRad);
    EXPECT_EQ(a.force_down_lb, b.force_down_lb);
    EXPECT_EQ(a.moment_bow_up_lb_ft, b.moment_bow_up_lb_ft);
    EXPECT_EQ(a.suction_up_lb, b.suction_up_lb);
  }
}

double RmsForce(const WaveField& field, double z) {
  double sum2 = 0.0;
  const int n = 1200;
  for (int i = 0; i < n; ++i) {
    const double f = field.Loads(0.25 * i, z, 0.0).force_down_lb;
    sum2 += f * f;
  }
  return std::sqrt(sum2 / n);
}

TEST(WavesLoads, LoadsGrowAsTheBoatRises) {
  const SuboffModel model = Model6kt();
  for (double heading : {kHeadSeasDeg, kBeamSeasDeg}) {
    WaveFieldOptions o;
    o.heading_deg = heading;
    const WaveField field(model, SeaStateByNumber(4), o);
    double previous_rms = 0.0, previous_suction = 0.0;
    for (double z : {90.0, 70.0, 55.0, 40.0, 30.0}) {
      const double rms = RmsForce(field, z);
      const double suction = field.Loads(0.0, z, 0.0).suction_up_lb;
      EXPECT_GT(rms, previous_rms) << "depth " << z;
      EXPECT_GT(suction, previous_suction) << "depth " << z;
      previous_rms = rms;
      previous_suction = suction;
    }
  }
}

TEST(WavesLoads, SameSeedSameLoadsOtherSeedOtherLoads) {
  const SuboffModel model = Model6kt();
  WaveFieldOptions o;
  o.realisation.seed = 11;
  const WaveField a(model, SeaStateByNumber(3), o);
  const WaveField b(model, SeaStateByNumber(3), o);
  o.realisation.seed = 12;
  const WaveField c(model, SeaStateByNumber(3), o);
  for (double t : {0.0, 10.0, 250.0}) {
    const WaveLoads la = a.Loads(t, 55.0, 0.02), lb = b.Loads(t, 55.0, 0.02),
                    lc = c.Loads(t, 55.0, 0.02);
    EXPECT_EQ(la.force_down_lb, lb.force_down_lb);
    EXPECT_EQ(la.moment_bow_up_lb_ft, lb.moment_bow_up_lb_ft);
    EXPECT_EQ(la.suction_up_lb, lb.suction_up_lb);
    EXPECT_NE(la.force_down_lb, lc.force_down_lb);
    EXPECT_NE(la.moment_bow_up_lb_ft, lc.moment_bow_up_lb_ft);
  }
}

// Ensemble members that redraw only the phases share the case's table (docs/robustness.md): the
// loads of WithPhases equal, bit for bit, those of a field built from the same components with
// the new phases, and the base field's own loads are unchanged by the sharing.
TEST(WavesLoads, WithPhasesEqualsAFieldBuiltWithThosePhases) {
  const SuboffModel model = Model6kt();
  for (bool vectorised : {false, true}) {
    for (bool slowly_varying : {false, true}) {
      WaveFieldOptions o;
      o.realisation.seed = 11;
      o.vectorised_loads = vectorised;
      o.slowly_varying_suction = slowly_varying;
      const WaveField base(model, SeaStateByNumber(3), o);
      const WaveLoads before = base.Loads(12.0, 50.0, 3.0 * units::kDegToRad);
      WaveFieldOptions other = o;
      other.realisation.seed = 12;
      std::vector<double> phases;
      std::vector<WaveComponent> components = base.components();
      const std::vector<WaveComponent> drawn = RealiseSea(SeaStateByNumber(3), other.realisation, model.hull.gravity_ft_s2);
      for (std::size_t i = 0; i < components.size(); ++i) {
        phases.push_back(drawn[i].phase_rad);
        components[i].phase_rad = drawn[i].phase_rad;
      }
      const std::shared_ptr<const WaveField> shared = base.WithPhases(phases);
      WaveFieldOptions own = o;
      own.speed_ft_s = base.speed_ft_s();
      const WaveField built(base.hull(), components, own, model.hull.water_density_slug_ft3,
                            model.hull.gravity_ft_s2);
      for (double t : {0.0, 10.0, 250.0})
        for (double th : {-20.0, -2.5, 0.0, 1.7, 14.0}) {
          const WaveLoads a = shared->Loads(t, 55.0, th * units::kDegToRad), b = built.Loads(t, 55.0, th * units::kDegToRad);
          EXPECT_EQ(a.force_down_lb, b.force_down_lb) << t << " " << th;
          EXPECT_EQ(a.moment_bow_up_lb_ft, b.moment_bow_up_lb_ft) << t << " " << th;
          EXPECT_EQ(a.suction_up_lb, b.suction_up_lb) << t << " " << th;
          EXPECT_EQ(a.suction_fluctuation_up_lb, b.suction_fluctuation_up_lb) << t << " " << th;
        }
      EXPECT_NE(shared->Loads(10.0, 55.0, 0.0).force_down_lb, base.Loads(10.0, 55.0, 0.0).force_down_lb);
      const WaveLoads after = base.Loads(12.0, 50.0, 3.0 * units::kDegToRad);
      EXPECT_EQ(after.force_down_lb, before.force_down_lb);
      EXPECT_EQ(after.moment_bow_up_lb_ft, before.moment_bow_up_lb_ft);
    }
  }
  const WaveField base(model, SeaStateByNumber(3), WaveFieldOptions{});
  EXPECT_THROW(base.WithPhases({0.0, 1.0}), std::invalid_argument);
}

TEST(WavesLoads, ScaleFactorsScaleTheirOwnLoadsOnly) {
  const SuboffModel model = Model6kt();
  const WaveField base(model, SeaStateByNumber(4), WaveFieldOptions{});
  WaveFieldOptions o;
  o.first_order_scale = 2.5;
  o.suction_scale = 4.0;
  const WaveField scaled(model, SeaStateByNumber(4), o);
  const WaveLoads a = base.Loads(9.0, 50.0, 0.03), b = scaled.Loads(9.0, 50.0, 0.03);
  EXPECT_NEAR(b.force_down_lb / a.force_down_lb, 2.5, 1e-12);
  EXPECT_NEAR(b.moment_bow_up_lb_ft / a.moment_bow_up_lb_ft, 2.5, 1e-12);
  EXPECT_NEAR(b.suction_up_lb / a.suction_up_lb, 4.0, 1e-12);
  EXPECT_NEAR(b.suction_moment_bow_up_lb_ft / a.suction_moment_bow_up_lb_ft, 4.0, 1e-12);
}

TEST(WavesLoads, DisturbanceIsTheInverseInertiaOfTheNetLoads) {
  const SuboffModel model = Model6kt();
  const WaveField field(model, SeaStateByNumber(4), WaveFieldOptions{});
  const WaveLoads l = field.Loads(20.0, 55.0, 0.01);
  const Eigen::Vector2d d = WaveField::Disturbance(model, l);
  const Eigen::Vector2d back = model.disturbance_inertia * d;
  EXPECT_NEAR(back(0), l.force_down_lb - l.suction_up_lb, 1e-9 * std::abs(l.force_down_lb));
  EXPECT_NEAR(back(1), l.moment_bow_up_lb_ft + l.suction_moment_bow_up_lb_ft,
              1e-9 * std::abs(l.moment_bow_up_lb_ft));
  EXPECT_DOUBLE_EQ(field.speed_ft_s(), model.speed_ft_s);
}

// The elevation the moving hull sees is the earth-frame sea at X = u t + x (head seas) and the
// same at every station in beam seas.
TEST(WavesLoads, EncounterFrameElevation) {
  const SuboffModel model = Model6kt();
  WaveFieldOptions o;
  const WaveField head(model, SeaStateByNumber(3), o);
  o.heading_deg = kBeamSeasDeg;
  const WaveField beam(model, SeaStateByNumber(3), o);
  for (double t : {0.0, 13.0, 400.0}) {
    for (double x : {-120.0, 0.0, 150.0}) {
      EXPECT_NEAR(head.SurfaceElevationFt(t, x),
                  SurfaceElevationFt(head.components(), x + model.speed_ft_s * t, t), 1e-9);
      EXPECT_EQ(beam.SurfaceElevationFt(t, x), beam.SurfaceElevationFt(t, 0.0));
    }
  }
}

// Slowly varying second order (WaveFieldOptions::slowly_varying_suction). One regular wave has
// no difference frequency: the fluctuation is zero and the mean is unchanged.
TEST(WavesSecondOrder, OneRegularWaveHasNoFluctuation) {
  WaveFieldOptions o = Options(kHeadSeasDeg);
  o.slowly_varying_suction = true;
  const WaveComponent w = RegularWave(0.7, 3.0, 0.4);
  const WaveField sv(HullProfile::Cylinder(300.0, 17.0), {w}, o, kRho, units::kStandardGravityFtS2);
  const WaveField mean(HullProfile::Cylinder(300.0, 17.0), {w}, Options(kHeadSeasDeg), kRho, units::kStandardGravityFtS2);
  for (double t : {0.0, 3.3, 70.0}) {
    const WaveLoads a = sv.Loads(t, 55.0, 0.05), b = mean.Loads(t, 55.0, 0.05);
    EXPECT_NEAR(a.suction_fluctuation_up_lb, 0.0, 1e-9 * b.suction_up_lb);
    EXPECT_NEAR(a.suction_fluctuation_moment_bow_up_lb_ft, 0.0, 1e-9 * b.suction_up_lb * 300.0);
    EXPECT_EQ(a.suction_up_lb, b.suction_up_lb);
    EXPECT_EQ(b.suction_fluctuation_up_lb, 0.0);  // off by default
  }
}

// Two beam waves on a level uniform cylinder, by hand: V = c1 + c2, W = k1 c1 + k2 c2 with
// c_i = omega_i a_i e^{-k_i z} e^{i chi_i}, so Re(conj(V) W) minus its diagonal is
// (k1 + k2) |c1| |c2| cos(chi1 - chi2), the same at every station (beam seas):
//   fluctuation = 2 rho A L (k1 + k2) omega1 omega2 a1 a2 e^{-(k1 + k2) z} cos(chi1 - chi2),
// at the difference frequency omega1 - omega2, and no moment.
TEST(WavesSecondOrder, TwoBeamWavesOnACylinderMatchTheClosedForm) {
  WaveFieldOptions o = Options(kBeamSeasDeg);
  o.slowly_varying_suction = true;
  const double L = 300.0, R = 17.0, A = kPi * R * R, z = 55.0;
  const WaveComponent w1 = RegularWave(0.70, 2.0, 0.3), w2 = RegularWave(0.78, 1.5, 2.1);
  const WaveField field(HullProfile::Cylinder(L, R), {w1, w2}, o, kRho, units::kStandardGravityFtS2);
  const double k1 = w1.wavenumber_per_ft, k2 = w2.wavenumber_per_ft;
  const double amp = 2.0 * kRho * A * L * (k1 + k2) * w1.omega_rad_s * w2.omega_rad_s *
                     w1.amplitude_ft * w2.amplitude_ft * std::exp(-(k1 + k2) * z);
  for (double t : {0.0, 11.0, 40.0, 77.7}) {
    const double chi = (w1.omega_rad_s - w2.omega_rad_s) * t + w1.phase_rad - w2.phase_rad;
    const WaveLoads l = field.Loads(t, z, 0.0);
    EXPECT_NEAR(l.suction_fluctuation_up_lb, amp * std::cos(chi), 1e-6 * amp) << "t " << t;
    EXPECT_NEAR(l.suction_fluctuation_moment_bow_up_lb_ft, 0.0, 1e-6 * amp * L);
    const WaveLoads q = field.LoadsByQuadrature(t, z, 0.0);
    EXPECT_NEAR(q.suction_fluctuation_up_lb, l.suction_fluctuation_up_lb, 1e-9 * amp);
  }
}

// In an irregular sea the fluctuation averages to zero (difference-frequency cosines), has a
// size of the order of the mean (wave groups), and enters the net force with the mean.
TEST(WavesSecondOrder, IrregularSeaFluctuationHasZeroMeanAndTheSizeOfTheMean) {
  const SuboffModel m = Model6kt();
  WaveFieldOptions o;
  o.heading_deg = kBeamSeasDeg;
  o.realisation.components = 24;
  o.realisation.seed = 7;
  o.slowly_varying_suction = true;
  const WaveField field(m, SeaStateByNumber(4), o);
  double mean = 0.0, fluct = 0.0, fluct2 = 0.0;
  int n = 0;
  for (double t = 0.0; t < 4000.0; t += 0.5, ++n) {
    const WaveLoads l = field.Loads(t, 55.0, 0.0);
    mean += l.suction_up_lb;
    fluct += l.suction_fluctuation_up_lb;
    fluct2 += l.suction_fluctuation_up_lb * l.suction_fluctuation_up_lb;
    EXPECT_EQ(l.TotalForceDownLb(),
              l.force_down_lb - (l.suction_up_lb + l.suction_fluctuation_up_lb));
  }
  mean /= n;
  const double sd = std::sqrt(fluct2 / n);
  EXPECT_LT(std::abs(fluct / n), 0.1 * mean);
  EXPECT_GT(sd, 0.3 * mean);
  EXPECT_LT(sd, 3.0 * mean);
}

TEST(WavesLoads, InvalidOptionsNameTheField) {
  WaveFieldOptions o;
  o.table_points = 1;
  try {
    WaveField(Model6kt(), SeaStateByNumber(3), o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("table_points = 1"), std::string::npos) << e.what();
  }
  try {
    WaveField(HullProfile::Cylinder(10.0, 1.0), {RegularWave(1.0, 1.0, 0.0)}, WaveFieldOptions{},
              kRho, units::kStandardGravityFtS2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed_ft_s must be set"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smc::waves

namespace smc::waves {
namespace {

// A long build reports its progress (scenarios/README.md, resource bounds): once per component, in order, and the
// field is the same as without a listener.
TEST(WaveFieldBuild, ReportsEveryComponentInOrder) {
  const SuboffModel model = Model6kt();
  WaveFieldOptions o;
  o.realisation.components = 24;
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  const WaveField a(model, SeaStateByNumber(4), o,
                    [&](std::size_t done, std::size_t total) { calls.emplace_back(done, total); });
  ASSERT_EQ(calls.size(), 24u);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, i + 1);
    EXPECT_EQ(calls[i].second, 24u);
  }
  const WaveField b(model, SeaStateByNumber(4), o);
  EXPECT_EQ(a.Loads(30.0, 50.0, 0.01).force_down_lb, b.Loads(30.0, 50.0, 0.01).force_down_lb);
}

}  // namespace
}  // namespace smc::waves
