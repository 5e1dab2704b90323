#include "engine/compile/units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace liftplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Si(const char* text, Dimension d) {
  const QuantityResult q = ParseQuantity(text, d);
  EXPECT_TRUE(q.ok) << text << ": " << q.error;
  return q.value;
}

TEST(Units, EveryUnitTheFormatPromisesConvertsToSi) {
  EXPECT_DOUBLE_EQ(Si("12 m", Dimension::kLength), 12.0);
  EXPECT_DOUBLE_EQ(Si("60 mm", Dimension::kLength), 0.06);
  EXPECT_DOUBLE_EQ(Si("2 km", Dimension::kLength), 2000.0);
  EXPECT_DOUBLE_EQ(Si("150 t", Dimension::kMass), 150000.0);
  EXPECT_DOUBLE_EQ(Si("750 kg", Dimension::kMass), 750.0);
  EXPECT_DOUBLE_EQ(Si("5e8 N", Dimension::kForce), 5e8);
  EXPECT_DOUBLE_EQ(Si("49 kN", Dimension::kForce), 49000.0);
  EXPECT_DOUBLE_EQ(Si("8 MN", Dimension::kForce), 8e6);
  EXPECT_DOUBLE_EQ(Si("3 N*m", Dimension::kMoment), 3.0);
  EXPECT_DOUBLE_EQ(Si("3 kN*m", Dimension::kMoment), 3000.0);
  EXPECT_DOUBLE_EQ(Si("3 MN*m", Dimension::kMoment), 3e6);
  EXPECT_DOUBLE_EQ(Si("45 deg", Dimension::kAngle), kPi / 4.0);
  EXPECT_DOUBLE_EQ(Si("0.5 rad", Dimension::kAngle), 0.5);
  EXPECT_DOUBLE_EQ(Si("10 s", Dimension::kTime), 10.0);
  EXPECT_DOUBLE_EQ(Si("2 min", Dimension::kTime), 120.0);
  EXPECT_DOUBLE_EQ(Si("0.5 m/s", Dimension::kSpeed), 0.5);
  EXPECT_DOUBLE_EQ(Si("30 m/min", Dimension::kSpeed), 0.5);
  EXPECT_DOUBLE_EQ(Si("1 deg/s", Dimension::kAngularSpeed), kPi / 180.0);
  EXPECT_DOUBLE_EQ(Si("12 kg/m", Dimension::kLinearDensity), 12.0);
  EXPECT_DOUBLE_EQ(Si("0.02 t/m", Dimension::kLinearDensity), 20.0);
  EXPECT_DOUBLE_EQ(Si("9.81 m/s^2", Dimension::kAcceleration), 9.81);
  EXPECT_DOUBLE_EQ(Si("2 t*m^2", Dimension::kInertia), 2000.0);
  EXPECT_DOUBLE_EQ(Si("2 %", Dimension::kDimensionless), 0.02);
}

// A dimensional value needs its unit: '50' for a mass would be 50 kg, '90' for a slew 90 rad.
TEST(Units, ADimensionalNumberWithoutItsUnitIsRefusedWithTheUnitMeant) {
  const auto error = [](const char* text, Dimension d) {
    const QuantityResult q = ParseQuantity(text, d);
    EXPECT_FALSE(q.ok) << text;
    return q.error;
  };
  EXPECT_EQ(error("90", Dimension::kAngle),
            "expected an angle with its unit, got '90' with none; did you mean '90 deg' or "
            "'90 rad'?");
  EXPECT_EQ(error("50", Dimension::kMass),
            "expected a mass with its unit, got '50' with none; did you mean '50 t' or '50 kg'?");
  EXPECT_EQ(error("-3.5e2", Dimension::kLength),
            "expected a length with its unit, got '-3.5e2' with none; did you mean '-3.5e2 m'?");
  EXPECT_EQ(error("0.01", Dimension::kTime),
            "expected a time with its unit, got '0.01' with none; did you mean '0.01 s'?");
  EXPECT_EQ(error("5e8", Dimension::kForce),
            "expected a force with its unit, got '5e8' with none; did you mean '5e8 kN' or "
            "'5e8 N'?");
  // Every dimension but a plain number's.
  for (Dimension d :
       {Dimension::kLength, Dimension::kMass, Dimension::kForce, Dimension::kMoment,
        Dimension::kAngle, Dimension::kTime, Dimension::kSpeed, Dimension::kAngularSpeed,
        Dimension::kAcceleration, Dimension::kAngularAcceleration, Dimension::kLinearDensity,
        Dimension::kInertia, Dimension::kStiffness, Dimension::kPower}) {
    EXPECT_NE(error("1.5", d).find("with its unit"), std::string::npos);
  }
}

// Zero is zero in every unit ([0, 0, 3 m]); a plain number is a plain number.
TEST(Units, ZeroAndDimensionlessNumbersNeedNoUnit) {
  EXPECT_DOUBLE_EQ(Si("0", Dimension::kLength), 0.0);
  EXPECT_DOUBLE_EQ(Si("0.0", Dimension::kAngle), 0.0);
  EXPECT_DOUBLE_EQ(Si("-0", Dimension::kMass), 0.0);
  EXPECT_DOUBLE_EQ(Si("1.25", Dimension::kDimensionless), 1.25);
  EXPECT_DOUBLE_EQ(Si("-3.5e2", Dimension::kDimensionless), -350.0);
}

TEST(Units, SpacingIsFree) {
  EXPECT_DOUBLE_EQ(Si("150t", Dimension::kMass), 150000.0);
  EXPECT_DOUBLE_EQ(Si("  150   t ", Dimension::kMass), 150000.0);
  EXPECT_DOUBLE_EQ(Si("3deg", Dimension::kAngle), 3.0 * kPi / 180.0);
}

TEST(Units, UnknownUnitListsTheKnownOnes) {
  const QuantityResult q = ParseQuantity("5 tonnes", Dimension::kMass);
  ASSERT_FALSE(q.ok);
  EXPECT_EQ(q.error, "unknown unit 'tonnes' in '5 tonnes'; a mass takes kg, t");
}

TEST(Units, WrongDimensionSaysWhatItIs) {
  const QuantityResult q = ParseQuantity("5 m", Dimension::kMass);
  ASSERT_FALSE(q.ok);
  EXPECT_EQ(q.error,
            "expected a mass such as '75 t', got '5 m' (a length); units for a mass: kg, t");
}

TEST(Units, RejectsWhatIsNotANumber) {
  for (const char* bad :
       {"", "t", "abc", "nan", "inf", "-inf", "0x10", "1e999 m", "5 5 m", "NaN t"}) {
    const QuantityResult q = ParseQuantity(bad, Dimension::kLength);
    EXPECT_FALSE(q.ok) << "'" << bad << "' was accepted as " << q.value;
    EXPECT_FALSE(q.error.empty());
  }
}

TEST(Units, KnownUnitsCoverEveryDimension) {
  for (Dimension d : {Dimension::kLength, Dimension::kMass, Dimension::kForce, Dimension::kMoment,
                      Dimension::kAngle, Dimension::kTime, Dimension::kSpeed,
                      Dimension::kAngularSpeed, Dimension::kAcceleration, Dimension::kLinearDensity,
                      Dimension::kInertia, Dimension::kStiffness}) {
    EXPECT_FALSE(KnownUnits(d).empty()) << DimensionNoun(d);
    // The example in messages parses in its own dimension.
    EXPECT_TRUE(ParseQuantity(DimensionExample(d), d).ok) << DimensionExample(d);
  }
}

}  // namespace
}  // namespace liftplan
