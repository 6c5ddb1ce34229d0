// A three-dimensional panel method, zero speed, deep water or a flat sea floor at finite
// depth: VesselModel -> HydroDB, from the
// same hull sections as strip theory (hull_mesh.hpp). For design-stage hulls that strip
// theory describes badly (short, blunt bodies: barges, pontoons; L/B below about 6).
//
//  - Constant-strength sources on flat panels of the port half, the mirror image in the
//    centre plane by symmetry (symmetric problem: surge, heave, pitch; antisymmetric: sway,
//    roll, yaw), collocation at the panel centroids (Hess & Smith 1964). The body condition
//    d phi / dn = V_n gives -2 pi sigma_i + sum_j sigma_j dG_ij/dn_i = V_n,i.
//  - Green function free_surface_green.hpp (deep water) or finite_depth_green.hpp (a flat sea
//    floor): the Rankine parts 1/r, 1/r1 (and the floor image 1/r2) integrated exactly over
//    each panel (flat_panel.hpp), the wave part by one point per panel, or 2x2 Gauss points
//    when the field point is near the panel's image above the surface.
//  - Radiation: -rho w^2 int psi_j n_i dS = w^2 A_ij - i w B_ij (d psi_j / dn = n_j).
//  - Excitation: Froude-Krylov plus the diffraction potential (d phi_D / dn = -d phi_0 / dn),
//    F_i = i w rho int (phi_0 + phi_D) n_i dS, phi_0 = (i g / w) e^{kz - i k (x cos b + y sin b)}.
//  - Mass and hydrostatics: those of strip theory (mass_properties), from the sections.
//  - Irregular frequencies: a source formulation fails near the eigenfrequencies of the
//    interior problem (Dirichlet on the wetted hull, free surface on the interior waterplane;
//    for a box k = pi sqrt(m^2/L^2 + n^2/B^2), K = k coth(k T): 1.537 rad/s for 100 x 20 x 5 m).
//    Removal (option irregular_frequencies) by the extended boundary integral equation
//    (Ohmatsu 1975; Kleinman 1982; Lee, Newman & Zhu 1996, IJNMF 23; WAMIT IRR=1): sources
//    also on a lid, the interior waterplane z = 0 (interior_waterplane_mesh), where the rigid-lid
//    condition d phi / dz = 0 is imposed just below it. With source and field point on z = 0,
//    dG/dz = K G for every source but the field point's own panel, whose sheet and image give a
//    4 pi sigma jump, so the lid rows are 4 pi sigma_i + K phi_i = 0 (phi from the S matrix, no
//    normal derivative of the log-singular wave part needed). The interior problem then has
//    phi = 0 on the hull and d phi / dz = 0 on the lid: only phi = 0, at every frequency.
//    (Capytaine instead puts its lid slightly below z = 0 with a Neumann condition, avoiding
//    panels on the free surface; a lid at 0.2 m below gives the same results here within 1 %.)
//    The lid carries no pressure force: A, B and F integrate over the hull only. Its wave part
//    near a field point uses 4x4 Gauss points (converged: 8x8 and 16x16 change < 0.2 %).
//    The lid and the waterline: on a uniform mesh the lid changes sway and yaw below the first
//    irregular frequency (box, 2 m: A22 +9.5 % at 1.2 rad/s, +24 % at 1.4), though in the
//    continuous problem the exterior solution cannot depend on the lid condition. Cause
//    (measured; not the influence integrals, which match a brute-force quadrature of G to 1e-5,
//    nor z = 0): d phi / dz = 0 on the lid is incompatible at the waterline with the hull value
//    phi, whose vertical derivative there is K phi, so the interior potential has an r ln r
//    corner term and the hull's source strength a ln(depth) singularity that uniform panels do
//    not resolve (an interior point source, 2 m: hull potential error 0.3 % without the lid,
//    4.5 % with it, 4.8 % at 1.25 m). Grading the girth towards z = 0 (hull_mesh.hpp, top panel
//    size / 2^levels, x 1.5 per panel downwards) resolves it: at 6 levels lid vs no lid agree
//    to A22 +0.7 %, A66 +0.5 % at 1.2 rad/s, B22, B66 within 0.3 %, heave and pitch 0.2 %.
//    The graded mesh has about 1.8 x the panels, so by default (lid_above_limit) the plain,
//    uniform formulation serves below 0.95 x the first irregular frequency (it reproduces
//    Capytaine) and the graded hull with the lid (lid_waterline_refinement = 6) above; at the
//    switch the two differ by about 1 % in A and up to 5 % in the (small) heave and pitch
//    damping (box, 1.4 rad/s; tests/hydro/panel_method_test.cpp).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "hydro/panel/hull_mesh.hpp"
#include "hydro/vessel.hpp"

namespace workability::hydro {

/// What to do about the irregular frequencies (see above); the limit is 0.95 x the first one.
enum class IrregularFrequencies {
  /// No lid below the limit (the plain formulation, which reproduces Capytaine), the lid at
  /// and above it, where the plain formulation is useless. The default.
  lid_above_limit,
  refuse,          ///< no lid; a frequency at or above the limit is an InputError
  lid_everywhere,  ///< the lid at every frequency (diagnostics: see the known issue above)
  ignore,          ///< no lid, no refusal (diagnostics: shows the spikes the lid removes)
};

/// The largest mesh the dense solver takes: panels per half hull (hull and lid together). The
/// solver holds about 200 N^2 bytes (influence matrices, and one complex system per thread), so
/// 6000 panels need about 7 GiB; finer meshes are refused before any matrix is allocated
/// (docs/formats/limits.md).
inline constexpr std::size_t max_panels_per_half = 6000;
/// Bytes the dense solver needs for a mesh of `panels` per half hull on `threads` threads.
[[nodiscard]] double panel_solver_bytes(std::size_t panels, int threads);

struct PanelMethodOptions {
  std::vector<double> omega_rad_s;  ///< [rad/s], strictly ascending, > 0 (below the irregular limit without a lid)
  std::vector<double> heading_rad;  ///< wave propagation directions [rad], ascending
  double rho_kg_m3 = 1025.0;
  double g_m_s2 = 9.80665;
  double panel_size_m = 2.0;  ///< target panel edge [m]
  int threads = 0;            ///< over the frequencies; 0: all cores. Results do not depend on it.
  IrregularFrequencies irregular_frequencies = IrregularFrequencies::lid_above_limit;
  /// Grading of the hull's girth towards the waterline (hull_mesh.hpp): top panel
  /// panel_size_m / 2^levels, 0..20; 0: none (uniform). With the lid, 6 levels remove the
  /// known issue (above) to within 1 % below 1.4 rad/s on the box; costs panels.
  int waterline_refinement = 0;
  /// The same grading for the mesh used with the lid (above the limit): there it is needed,
  /// since the lid's corner singularity at the waterline is what uniform panels miss.
  int lid_waterline_refinement = 6;
  /// The sea floor's depth [m], flat; infinity: deep water. In finite depth the Green function
  /// is free surface plus sea floor (finite_depth_green.hpp; docs/panel_method.md, "Finite
  /// water depth") and the incident wave has the finite-depth wave number and profile.
  double water_depth_m = std::numeric_limits<double>::infinity();
  /// Mean drift in surge and sway by the far-field momentum balance (Maruo; docs/panel_method.md,
  /// "Mean wave drift"), from the motions of the body's own equations (no viscous damping on
  /// the vessel path). The other four components are NaN: not computed.
  bool mean_drift = false;
};

[[nodiscard]] std::vector<std::string> validate(const PanelMethodOptions& options);

/// The first irregular frequency of the source formulation for the mesh [rad/s]
/// (rectangular-box estimate from the waterline length and breadth and the draught).
[[nodiscard]] double first_irregular_frequency(const panel::HullMesh& mesh, double draught_m, double g_m_s2);

/// The panel-method database. Throws InputError if the options are invalid or, with
/// IrregularFrequencies::refuse, a frequency is at or above 0.95 x the first irregular frequency.
[[nodiscard]] HydroDB panel_method_database(const VesselModel& vessel, const PanelMethodOptions& options);

/// A body given by its panels instead of sections (a WAMIT .gdf, hydro/io/wamit_gdf.hpp), with
/// its mass properties from elsewhere (a WAMIT .frc and .hst, say). No lid can be built
/// without sections: frequencies at or above 0.95 x the mesh's first irregular frequency are
/// refused (IrregularFrequencies::ignore lets them through, for diagnostics).
struct PanelBody {
  std::string name;                           ///< for messages and the provenance
  std::vector<panel::FlatPanel> port_half;    ///< y >= 0, normals out of the body; mirrored in y = 0
  Matrix6 mass = Matrix6::Zero();             ///< about the body-frame origin
  Matrix6 hydrostatic_stiffness = Matrix6::Zero();
  Matrix6 external_damping = Matrix6::Zero(); ///< linear, in the motions and the drift's absorbed power
  Eigen::Vector3d centre_of_gravity_m = Eigen::Vector3d::Zero();
};
/// The far-field normalisation's check: the radiation damping's diagonal at each frequency
/// from the Kochin functions, 4 pi rho w K int |H_j|^2 dtheta, to compare with the database's.
struct FarFieldCheck {
  std::vector<Vector6> damping;
  /// With mean_drift, per [iw * nb + ib] and unit wave amplitude: the power the body scatters,
  /// the power its external damping absorbs, and the power it takes from the incident wave
  /// (optical theorem) [W/m^2]; energy is conserved when the last is the sum of the first two.
  std::vector<std::array<double, 3>> energy;
};
[[nodiscard]] HydroDB panel_method_database(const PanelBody& body, const PanelMethodOptions& options,
                                            FarFieldCheck* check = nullptr);

}  // namespace workability::hydro
