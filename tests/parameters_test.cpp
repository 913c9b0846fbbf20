// Parameter tables: one declaration per field gives validation, set/get by name, the flat
// vector and JSON, and the file reader reports where a bad value was written.
#include "auvsim/core/parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "auvsim/control/bc.hpp"
#include "auvsim/control/bismc.hpp"
#include "auvsim/io/json.hpp"
#include "auvsim/model/vehicle.hpp"

namespace auvsim {
namespace {

using control::BcDepthGains;
using control::BismcDepthGains;
using control::BismcHeadingGains;

TEST(ParametersTest, TablesNameEveryFieldOnceWithAUnit) {
  EXPECT_EQ(parameter_names<HydroCoefficients>().size(), 26u);
  EXPECT_EQ(parameter_names<BismcDepthGains>().size(), 16u);
  for (const auto& p : BismcHeadingGains::parameters()) {
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
  const auto names = parameter_names<BismcHeadingGains>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
  }
}

TEST(ParametersTest, SetAndGetByNameRoundTripAndUnknownNamesSuggest) {
  BismcHeadingGains g;
  set_parameter(g, "k1", 3.5);
  EXPECT_EQ(g.k1, 3.5);
  EXPECT_EQ(get_parameter(g, "k1"), 3.5);
  set_parameter(g, "form", 1);  // choices by index
  EXPECT_EQ(g.form, control::BismcForm::lyapunov);
  for (double bad : {2.0, 0.5, -1.0, std::nan("")}) {
    EXPECT_THROW(set_parameter(g, "form", bad), InvalidParameterError) << bad;
  }
  EXPECT_EQ(g.form, control::BismcForm::lyapunov);
  try {
    set_parameter(g, "tua", 1.0);
    FAIL() << "unknown name accepted";
  } catch (const InvalidParameterError& error) {
    EXPECT_EQ(error.error().key, "tua");
    EXPECT_NE(std::string(error.what()).find("did you mean 'tau'"), std::string::npos);
  }
}

TEST(ParametersTest, RangesComeFromTheTable) {
  BcDepthGains g;
  EXPECT_FALSE(g.validate().has_value());
  g.k2 = -1;
  auto error = g.validate();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->key, "k2");
  EXPECT_NE(error->message.find("> 0"), std::string::npos);
  g.k2 = 6;
  g.theta_limit_deg = 90;  // open interval (0, 90)
  error = g.validate();
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->key, "theta_limit_deg");
  g.theta_limit_deg = std::nan("");
  EXPECT_TRUE(g.validate().has_value());
}

TEST(ParametersTest, DegreesAreWrittenAndCheckedInDegrees) {
  ServoParams servo;
  set_parameter(servo, "max_angle_deg", 30.0);
  EXPECT_DOUBLE_EQ(servo.max_angle_rad, deg_to_rad(30.0));
  EXPECT_DOUBLE_EQ(get_parameter(servo, "max_angle_deg"), 30.0);
  set_parameter(servo, "max_angle_deg", 95.0);
  ASSERT_TRUE(servo.validate().has_value());
  EXPECT_EQ(servo.validate()->key, "max_angle_deg");
}

TEST(ParametersTest, RelationsBetweenFieldsAreChecked) {
  BismcHeadingGains g;
  g.lambda = 0.1;  // λ given in the paper form
  ASSERT_TRUE(g.validate().has_value());
  EXPECT_EQ(g.validate()->key, "lambda");
  g.form = control::BismcForm::lyapunov;
  g.lambda = 0.01;  // below c1/(4 k1) = 0.0625
  ASSERT_TRUE(g.validate().has_value());
  g.lambda = 0.1;
  EXPECT_FALSE(g.validate().has_value());
  g.lambda = std::nan("");  // derived: c1/(2 k1)
  EXPECT_FALSE(g.validate().has_value());
}

TEST(ParametersTest, FlatVectorRoundTripsTheRealFields) {
  BismcDepthGains g;
  std::vector<double> v = to_vector(g);
  EXPECT_EQ(v.size(), 13u);  // 15 fields, 2 of them choices
  for (double& x : v) x *= 2;
  BismcDepthGains h;
  from_vector(h, v);
  EXPECT_EQ(h.outer_c1, 2 * g.outer_c1);
  EXPECT_EQ(h.theta_d_rate_tau, 2 * g.theta_d_rate_tau);
  EXPECT_EQ(h.theta_d_rate, g.theta_d_rate);  // choices untouched
  EXPECT_THROW(from_vector(h, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_EQ(h.outer_c1, 2 * g.outer_c1);  // a refused vector changes nothing
}

TEST(ParametersTest, JsonWritesChoicesByNameAndDerivedValuesAsNull) {
  const nlohmann::json j = parameters_json(BismcHeadingGains{});
  EXPECT_EQ(j.at("form"), "paper");
  EXPECT_TRUE(j.at("lambda").is_null());
  EXPECT_EQ(j.at("k1"), 2.0);
}

}  // namespace
}  // namespace auvsim
