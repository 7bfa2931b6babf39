#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <fstream>

#include "models/model_loader.h"
#include "models/suboff_model.h"
#include "pipeline/common/input_error.h"
#include "tests/support/scratch_dir.h"

namespace smc {
namespace {

SuboffModel Model() { return LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml"); }

// [x (5), planes (2), disturbance (2)] -> dx (5), for autodiff.
struct DynamicsFunctor {
  const SuboffModel& m;
  template <typename T>
  bool operator()(const T* p, T* dx) const {
    VerticalPlaneDerivatives(m, p, p + 5, p + 7, dx);
    return true;
  }
};

TEST(Dynamics, AutodiffJacobianMatchesFiniteDifferences) {
  SuboffModel m = Model();
  m.second_order = {0.3, -0.02, 0.01, 0.004, "test values"};  // exercise every term
  const double p0[9] = {0.7, -0.013, 0.11, 42.0, 100.0, 0.05, -0.2, 0.01, 0.0007};
  ceres::AutoDiffCostFunction<DynamicsFunctor, 5, 9> cost(new DynamicsFunctor{m});
  double dx[5], jac[45];
  const double* params[] = {p0};
  double* jacs[] = {jac};
  ASSERT_TRUE(cost.Evaluate(params, dx, jacs));
  for (int j = 0; j < 9; ++j) {
    double up[9], dn[9];
    std::copy(p0, p0 + 9, up);
    std::copy(p0, p0 + 9, dn);
    const double h = 1e-6 * std::max(1.0, std::abs(p0[j]));
    up[j] += h;
    dn[j] -= h;
    double fu[5], fd[5];
    VerticalPlaneDerivatives(m, up, up + 5, up + 7, fu);
    VerticalPlaneDerivatives(m, dn, dn + 5, dn + 7, fd);
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(jac[i * 9 + j], (fu[i] - fd[i]) / (2 * h), 1e-7) << "d dx" << i << "/ dp" << j;
  }
}

TEST(Dynamics, LinearisationAtRestIsTheLinearModel) {
  const SuboffModel m = Model();
  ceres::AutoDiffCostFunction<DynamicsFunctor, 5, 9> cost(new DynamicsFunctor{m});
  const double p0[9] = {0, 0, 0, 10.0, 0, 0, 0, 0, 0};
  double dx[5], jac[45];
  const double* params[] = {p0};
  double* jacs[] = {jac};
  ASSERT_TRUE(cost.Evaluate(params, dx, jacs));
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(jac[i * 9 + j], m.A(i, j), 1e-12) << i << "," << j;
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(jac[i * 9 + 5 + j], m.B(i, j), 1e-12);
  }
  EXPECT_NEAR(dx[kXe], m.speed_ft_s, 1e-12);
}

TEST(Dynamics, DisturbanceInertiaReproducesTheSeedsLoadPairs) {
  const SuboffModel m = Model();
  const Eigen::Vector2d heave = m.DisturbanceFromLoads(43e3, 220.4e3);
  EXPECT_NEAR(heave(0), 0.05, 1e-12);
  EXPECT_NEAR(heave(1), 0.0, 1e-12);
  const Eigen::Vector2d pitch = m.DisturbanceFromLoads(5e3, 4573e3);
  EXPECT_NEAR(pitch(0), 0.0, 1e-12);
  EXPECT_NEAR(pitch(1), 0.001, 1e-12);
}

TEST(ModelLoader, UnknownKeyNamesFileKeyAndLine) {
  const std::string path = test_support::TempPath("bad_model.yaml").string();
  std::string text;
  {
    std::ifstream in(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text += "spead_ft_s: 10.0\n";
  std::ofstream(path) << text;
  try {
    LoadModel(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "spead_ft_s");
    EXPECT_GT(e.line(), 40);
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(ModelLoader, WrongMatrixSizeIsAnError) {
  const std::string path = test_support::TempPath("bad_model2.yaml").string();
  std::string text;
  {
    std::ifstream in(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto pos = text.find("  - [ 0.0006, -0.0680,  -0.0034, 0.0]");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 37, "  - [ 0.0006, -0.0680,  -0.0034]");
  std::ofstream(path) << text;
  try {
    LoadModel(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "A[1]");
    EXPECT_NE(std::string(e.what()).find("4x4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smc
