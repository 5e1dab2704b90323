// Wave spectra and directional spreading, after DNV-RP-C205 (2021) 3.5.5 and 3.5.8.
//
// One-sided spectra in angular frequency w (rad/s), S(w) in m^2 s/rad, so that the variance of
// the surface elevation is m0 = integral S(w) dw and Hs = 4 sqrt(m0).
//   Pierson-Moskowitz: S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w / wp)^-4),   wp = 2 pi / Tp.
//   JONSWAP:           S_J(w)  = A_g S_PM(w) g^exp(-(w - wp)^2 / (2 s^2 wp^2)),
//                      A_g = 1 - 0.287 ln g,  s = 0.07 for w <= wp, 0.09 above.
// Pierson-Moskowitz is JONSWAP with g = 1. The normalising factor A_g is DNV's approximation:
// the m0 of S_J is Hs^2 / 16 to within about 1 % for 1 <= g <= 7.
#pragma once

#include <vector>

namespace liftplan {

// The peak enhancement factor DNV-RP-C205 3.5.5.5 takes when none is given:
// 5 for Tp / sqrt(Hs) <= 3.6, 1 for Tp / sqrt(Hs) >= 5, exp(5.75 - 1.15 Tp / sqrt(Hs)) between
// (Tp in s, Hs in m).
double DnvDefaultGamma(double hs, double tp);

struct WaveSpectrum {
  double hs = 0.0;     // significant wave height, m
  double tp = 0.0;     // peak period, s
  double gamma = 1.0;  // peak enhancement factor (1: Pierson-Moskowitz)

  double PeakFrequency() const;        // wp = 2 pi / Tp, rad/s
  double Density(double omega) const;  // S(w), m^2 s/rad; 0 for w <= 0
};

// cos-2s spreading, DNV-RP-C205 3.5.8.5: D(t) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2))
// cos^2s(t / 2) for the heading t relative to the mean, -pi < t <= pi. It integrates to 1.
double Cos2sSpreading(double s, double relative_heading);

// Headings drawn from the cos-2s spreading: the inverse of its cumulative distribution,
// tabulated once (Simpson's rule on 4096 panels over -pi..pi), inverted by linear
// interpolation between the table's points and two Newton steps.
class Cos2sSampler {
 public:
  explicit Cos2sSampler(double s);
  // The heading relative to the mean (-pi..pi) below which the fraction u (0..1) of the
  // energy lies.
  double Quantile(double u) const;

 private:
  double s_ = 1.0;
  double total_ = 1.0;  // the table's integral before normalising
  std::vector<double> heading_, cdf_;
};

}  // namespace liftplan
