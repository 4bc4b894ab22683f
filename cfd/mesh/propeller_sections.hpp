#pragma once
// Two-dimensional propeller blade sections, in chord units (../shared/data/propellers/):
//
//   naca66-dtrc-a0.8  NACA 66 (DTRC modified) thickness (Brockett 1966, DTMB Report 1780;
//                     the table of sections.md) on the NACA a = 0.8 mean line (Abbott & von
//                     Doenhoff 1959, eq. 4.26 in closed form), thickness laid perpendicular
//                     to the mean line:
//                       upper = (xi - y_t sin th, y_c + y_t cos th),
//                       lower = (xi + y_t sin th, y_c - y_t cos th),  tan th = dy_c/dxi,
//                     y_t = (t0/c) T(xi) / 2, y_c = (f0/c) F(xi); T and F are 1 at their maxima
//                     (T at xi = 0.45, F at xi = 0.5). T is the table interpolated by monotone
//                     cubic Hermite polynomials in sqrt(xi), which gives the round nose
//                     (T ~ sqrt(xi) at the leading edge); the trailing edge is blunt
//                     (T(1) = 0.0666).
//   wageningen-b      the Wageningen B-series section form of the outer radii: a flat face on
//                     the nose-tail line and a parabolic back on each side of the maximum
//                     thickness at xi = b (b/c of wageningen_b.md),
//                       upper = (xi, (t/c) (1 - P^2)),  lower = (xi, 0),
//                       P = (b - xi)/b (xi <= b),  P = (xi - b)/(1 - b) (xi > b),
//                     sharp leading and trailing edges. The series lifts the face near the
//                     edges at r/R < 0.7 (ordinates V1 of Oosterveld & van Oossanen 1975 /
//                     Kuiper 1992); those ordinates are not in wageningen_b.md, so this form
//                     is used at every radius.
//
// xi runs along the nose-tail line from the leading edge (0) to the trailing edge (1); y is
// normal to it, positive toward the back (suction side).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace freerun::cfd {

enum class SectionForm { naca66_dtrc_a08, wageningen_b };

/// "naca66-dtrc-a0.8" or "wageningen-b"; nullopt for another name.
std::optional<SectionForm> section_form_from_name(std::string_view name);
std::string section_form_name(SectionForm f);
/// The names section_form_from_name accepts.
const std::vector<std::string>& section_form_names();

/// NACA 66 (DTRC modified) thickness over maximum thickness, T(xi); T(0.45) = 1.
double naca66_dtrc_thickness(double xi);
/// The tabulated (xi, T) of sections.md.
const std::vector<std::pair<double, double>>& naca66_dtrc_table();

/// NACA a = 0.8 mean line for the design lift coefficient C_Li = 1: y/c and dy/dxi.
double a08_camber_cli1(double xi);
double a08_slope_cli1(double xi);
/// The maximum of a08_camber_cli1 (at xi = 0.5): 0.0679 in Abbott & von Doenhoff.
double a08_max_camber_cli1();
/// The tabulated (xi, f/f0) of sections.md.
const std::vector<std::pair<double, double>>& a08_table();

/// A point of a section, chord units.
struct SectionPoint {
  double xi = 0;  ///< along the nose-tail line from the leading edge
  double y = 0;   ///< normal to it, positive toward the back
};

/// One section: its form, maximum thickness t/c, maximum camber f/c (naca66-dtrc-a0.8) and
/// position of maximum thickness b/c (wageningen-b).
struct SectionShape {
  SectionForm form = SectionForm::naca66_dtrc_a08;
  double thickness = 0;           ///< t0/c
  double camber = 0;              ///< f0/c (naca66-dtrc-a0.8)
  double thickness_position = 0;  ///< b/c (wageningen-b)

  SectionPoint upper(double xi) const;
  SectionPoint lower(double xi) const;
};

/// True when upper(1) == lower(1) (a sharp trailing edge).
bool sharp_trailing_edge(SectionForm f);

}  // namespace freerun::cfd
