// Wave spectra: the shape and parameters of a point (non-directional) wave spectrum S(omega).
//
// Takes plain values (Hs, a period and which period it is, the JONSWAP gamma) and gives a
// validated Spectrum whose density S(omega) is in m^2 s/rad, plus a default frequency grid.
//
// Formulas (DNV-RP-C205 (2010), section 3.5.5; docs/method.md section 3):
//   Pierson-Moskowitz  S_PM(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (w/wp)^-4),   wp = 2 pi / Tp
//   JONSWAP            S_J(w)  = A_g S_PM(w) g^exp(-0.5 ((w - wp) / (sigma wp))^2)
//                      A_g = 1 - 0.287 ln g (normalisation), sigma = sigma_a (w <= wp) or
//                      sigma_b (w > wp), sigma_a = 0.07, sigma_b = 0.09.
//   Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3
//   T1/Tp = 0.7303 + 0.04936 g - 0.006556 g^2 + 0.0003610 g^3
// Pierson-Moskowitz, Bretschneider and ISSC: the original Pierson-Moskowitz (1964) spectrum is a
// fully developed sea with one parameter (wind speed). Written with Hs and Tp as two independent
// parameters it is the Bretschneider spectrum, which ISSC (1964) adopted in terms of the mean
// period T1 and ITTC in terms of Tz; DNV-RP-C205 calls this two-parameter form
// "Pierson-Moskowitz". All are the one shape above, JONSWAP with gamma = 1 (A_1 = 1), and
// differ only in which period is given: this module takes Tp, Tz or T1 and converts with the
// DNV-RP-C205 relations at gamma = 1 (Tz = 0.7118 Tp, T1 = 0.7735 Tp).
//
// Accuracy of the DNV relations (measured against moments of S itself, Simpson on 0.02..100 rad/s,
// see docs/validation/waves_spectra.csv): the normalisation gives m0 = Hs^2/16 within 0.33 % for
// 1 <= gamma <= 5 (worst at gamma = 1.5), 0.7 % low at 6 and 1.75 % low at 7
// (SpectrumParameters::exact_normalisation removes this); the Tz/Tp polynomial matches
// 2 pi sqrt(m0/m2) within 0.2 % (gamma = 1: exact PM value (5 pi / 4)^(-1/4) = 0.71038,
// polynomial 0.71177; gamma = 3.3: 0.77741 vs 0.77768).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

namespace workability::waves {

/// The spectral shape. Bretschneider, ISSC and modified PM are the same shape as
/// pierson_moskowitz (see the header comment) and parse to it.
enum class SpectrumShape { jonswap, pierson_moskowitz };
/// "jonswap", "pierson-moskowitz".
[[nodiscard]] const char* to_string(SpectrumShape shape);
/// Accepts "jonswap", "pierson-moskowitz" and its aliases "pm", "bretschneider", "issc",
/// "modified-pierson-moskowitz" (case-insensitive); throws InputError(file, where, ...) listing
/// the accepted names otherwise.
[[nodiscard]] SpectrumShape parse_spectrum_shape(std::string_view text, const std::string& file,
                                                 const std::string& where);

/// Which wave period a spectrum is given by.
enum class PeriodKind {
  tp,  ///< peak period Tp = 2 pi / omega_peak [s]
  tz,  ///< zero-upcrossing period Tz = 2 pi sqrt(m0 / m2) [s] (Tm02)
  t1,  ///< mean period T1 = 2 pi m0 / m1 [s] (Tm01)
};
/// "tp", "tz", "t1".
[[nodiscard]] const char* to_string(PeriodKind kind);
/// Accepts "tp", "tz", "t1" (case-insensitive); throws InputError(file, where, ...) otherwise.
[[nodiscard]] PeriodKind parse_period_kind(std::string_view text, const std::string& file,
                                           const std::string& where);

/// DNV-RP-C205 Tz/Tp of a JONSWAP spectrum [-] (0.7118 at gamma = 1, 0.7777 at 3.3, 0.8052 at 5).
[[nodiscard]] double tz_over_tp(double gamma);
/// DNV-RP-C205 T1/Tp of a JONSWAP spectrum [-].
[[nodiscard]] double t1_over_tp(double gamma);
/// DNV-RP-C205 JONSWAP normalisation A_g = 1 - 0.287 ln gamma [-].
[[nodiscard]] double jonswap_normalisation(double gamma);
/// The exact normalisation [-]: A_g with integral S_J d omega = Hs^2 / 16, from
/// 1 / A_g = 1 + 5 integral x^-5 exp(-5/4 x^-4) (gamma^r(x) - 1) dx, x = omega / omega_p
/// (the PM part integrates to 1/5 in closed form), by Simpson's rule (4000 intervals) on 1 - 8 sigma_a <= x <= 1 + 8 sigma_b.
[[nodiscard]] double jonswap_exact_normalisation(double gamma, double sigma_a = 0.07, double sigma_b = 0.09);

/// What the user gives: a shape, Hs and one period.
struct SpectrumParameters {
  SpectrumShape shape = SpectrumShape::jonswap;
  /// Significant wave height Hs = 4 sqrt(m0) [m], > 0.
  double hs_m = 1.0;
  /// The period [s], meaning given by period_kind; > 0. A peak period below 2 s draws a
  /// warning (see warnings()): usually a unit slip, a frequency in Hz or rad/s given where a
  /// period in seconds is expected.
  double period_s = 10.0;
  PeriodKind period_kind = PeriodKind::tp;
  /// JONSWAP peak enhancement factor [-], 1 <= gamma <= 7 (the DNV-RP-C205 range; its
  /// normalisation loses accuracy above 5). Ignored for pierson_moskowitz.
  double gamma = 3.3;
  /// JONSWAP spectral width below the peak [-], > 0.
  double sigma_a = 0.07;
  /// JONSWAP spectral width above the peak [-], > 0.
  double sigma_b = 0.09;
  /// false: the DNV-RP-C205 normalisation A_g = 1 - 0.287 ln gamma (m0 within 0.33 % of Hs^2/16
  /// for gamma <= 5, 1.75 % low at 7). true: A_g from a numerical integral of the shape, so that
  /// m0 = Hs^2/16 to 1e-8 for any gamma and sigmas.
  bool exact_normalisation = false;
};

/// Peak periods below this draw a unit-slip warning [s] (a peak period given in the wrong unit usually shows up as Tp below 2 s).
inline constexpr double unit_slip_tp_s = 2.0;

/// Errors: messages naming field, value and rule ("hs_m = -1 violates
/// 0 < hs_m < inf ..."); empty when the parameters are valid.
[[nodiscard]] std::vector<std::string> validate(const SpectrumParameters& parameters);
/// Warnings for valid but suspicious parameters (a peak period below unit_slip_tp_s, after
/// conversion from Tz or T1); the caller decides whether to note them (OutputFolder::note) or
/// to refuse. Empty when nothing is suspicious or the parameters are invalid.
[[nodiscard]] std::vector<std::string> warnings(const SpectrumParameters& parameters);

/// A resolved spectrum: everything S(omega) needs, with the peak period already converted.
struct Spectrum {
  SpectrumShape shape = SpectrumShape::jonswap;
  double hs_m = 1.0;           ///< significant wave height [m]
  double tp_s = 10.0;          ///< peak period [s]
  double gamma = 3.3;          ///< peak enhancement [-]; 1 for pierson_moskowitz
  double sigma_a = 0.07;       ///< width below the peak [-]
  double sigma_b = 0.09;       ///< width above the peak [-]
  double normalisation = 1.0;  ///< A_g [-], 1 for pierson_moskowitz

  [[nodiscard]] double omega_peak_rad_s() const;  ///< 2 pi / Tp [rad/s]
  [[nodiscard]] double tz_s() const;              ///< Tz by the DNV relation [s]
  [[nodiscard]] double t1_s() const;              ///< T1 by the DNV relation [s]
};

/// Builds a spectrum; throws InputError(source, "", all messages of validate() joined by "; ")
/// when the parameters are invalid. `source` names where the parameters came from (a file,
/// a field, an option).
[[nodiscard]] Spectrum make_spectrum(const SpectrumParameters& parameters, const std::string& source = "spectrum");

/// The same spectrum with another Hs [m] (S scales with Hs^2).
[[nodiscard]] Spectrum with_hs(Spectrum spectrum, double hs_m);

/// S(omega) [m^2 s/rad]; 0 for omega <= 0.
[[nodiscard]] double density(const Spectrum& spectrum, double omega_rad_s);
/// S at each omega [m^2 s/rad]; size = omega_rad_s.size().
[[nodiscard]] Eigen::VectorXd density(const Spectrum& spectrum, std::span<const double> omega_rad_s);

/// A geometric frequency grid: constant relative step, so that a spectrum is resolved equally
/// well at every peak period.
struct FrequencyGridOptions {
  double omega_min_rad_s = 0.1;   ///< first point [rad/s], > 0
  double omega_max_rad_s = 15.0;  ///< last point [rad/s], > omega_min_rad_s
  int count = 256;                ///< number of points, >= 3
};
[[nodiscard]] std::vector<std::string> validate(const FrequencyGridOptions& options);

/// omega_min .. omega_max geometrically spaced [rad/s], ascending, size = options.count.
/// The defaults (0.1..15 rad/s, 256 points, step 2 %) give m0 = Hs^2/16 within 0.5 % with the
/// trapezoid rule for 3 <= Tp <= 20 s and 1 <= gamma <= 5 (worst 0.36 %, at gamma = 1.5, nearly
/// all of it the DNV normalisation; the PM tail above 15 rad/s holds 5/4 (wp / 15)^4 = 0.05 % of
/// m0 at Tp = 3 s). Throws InputError if the options are invalid.
[[nodiscard]] std::vector<double> frequency_grid(const FrequencyGridOptions& options = {});

}  // namespace workability::waves
