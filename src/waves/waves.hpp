// The waves stage: wave spectra, directional sea states and short-term response statistics.
// Depends on core only and takes plain values (no RAO types): a response enters as a matrix
// |H(omega_i, beta_j)|^2 on the caller's frequency grid and directions.
//   spectrum.hpp    Spectrum (JONSWAP, Pierson-Moskowitz = Bretschneider = ISSC) from (Hs, Tp|Tz|T1),
//                   S(omega) [m^2 s/rad], DNV-RP-C205 period relations, a default frequency grid
//   sea_state.hpp   spreading (long-crested, cos-2s, cos-n), multi-component SeaState,
//                   directional spectrum S(omega, beta_j) as an nw x nb matrix
//   dispersion.hpp  finite-depth wave number and group velocity
//   statistics.hpp  quadrature, moments m0 m1 m2 m4, response spectra, Tz, significant /
//                   characteristic / MPM amplitudes, Rayleigh, Ochi-Bolton order statistics,
//                   the Statistic a criterion names
//   site_transformation.hpp  linear refraction and shoaling of a directional spectrum over
//                   straight parallel contours, harbour amplification tables (docs/site_waves.md)
#pragma once

#include "waves/sea_state.hpp"
#include "waves/site_transformation.hpp"
#include "waves/spectrum.hpp"
#include "waves/statistics.hpp"
