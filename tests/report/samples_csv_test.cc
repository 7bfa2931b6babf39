// The plotted data of the figures (pipeline/report/samples_csv.h): finite numbers at their
// significant digits, a non-finite one spelled as every table cell spells it.
#include "pipeline/report/samples_csv.h"

#include <gtest/gtest.h>

#include <limits>

namespace smc::report {
namespace {

TEST(SamplesCsv, NumbersAtTheirDigitsNonFiniteAsTheTables) {
  EXPECT_EQ(CsvNumber(1.0 / 3.0, 10), "0.3333333333");
  EXPECT_EQ(CsvNumber(-1234567.0, 6), "-1.23457e+06");
  EXPECT_EQ(CsvNumber(std::numeric_limits<double>::infinity(), 10), "inf");
  EXPECT_EQ(CsvNumber(-std::numeric_limits<double>::infinity(), 10), "-inf");
  EXPECT_EQ(CsvNumber(std::numeric_limits<double>::quiet_NaN(), 10), "failed");
  EXPECT_EQ(CsvNumber(-std::numeric_limits<double>::quiet_NaN(), 7), "failed");  // never "-nan"
  EXPECT_EQ(CsvNumber(std::numeric_limits<double>::quiet_NaN(), 7, "n/a"), "n/a");
}

TEST(SamplesCsv, APeriscopeRunWritesOneRowPerSample) {
  sim::Samples s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t : {0.0, 0.5}) {
    s.t_s.push_back(t), s.x_e_ft.push_back(10.0 * t), s.w_ft_s.push_back(0.125);
    s.q_rad_s.push_back(t > 0 ? nan : 0.0), s.theta_rad.push_back(0.0), s.z_ft.push_back(50.0);
    s.delta_bow_rad.push_back(0.1), s.delta_stern_rad.push_back(-0.2);
    s.F_d_ft_s2.push_back(std::numeric_limits<double>::infinity()), s.M_d_rad_s2.push_back(1e-7);
  }
  EXPECT_EQ(PeriscopeSamplesCsv(s, false),
            "t,x_e,w,q,theta_deg,z,delta_bow,delta_stern\n"
            "0,0,0.125,0,0,50,0.1,-0.2\n"
            "0.5,5,0.125,failed,0,50,0.1,-0.2\n");
  EXPECT_EQ(PeriscopeSamplesCsv(s, true),
            "t,x_e,w,q,theta_deg,z,delta_bow,delta_stern,F_d,M_d\n"
            "0,0,0.125,0,0,50,0.1,-0.2,inf,1e-07\n"
            "0.5,5,0.125,failed,0,50,0.1,-0.2,inf,1e-07\n");
}

}  // namespace
}  // namespace smc::report
