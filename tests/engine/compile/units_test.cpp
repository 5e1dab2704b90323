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

TEST(Units, PlainNumbersAreSi) {
  EXPECT_DOUBLE_EQ(Si("160000", Dimension::kMass), 160000.0);
  EXPECT_DOUBLE_EQ(Si("0.7853981633974483", Dimension::kAngle), kPi / 4.0);
  EXPECT_DOUBLE_EQ(Si("-3.5e2", Dimension::kLength), -350.0);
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
