// Unit conversions at the edges of hexbench.
//
// Everything inside the code is SI (m, rad, N, N·m, kg, s, Pa). Units appear only in YAML key
// names (`radius_mm`), command-line option names (`--x-mm`) and result column names
// (`err_x_um`). This header is the one conversion table: a key or column suffix maps to the
// factor that turns a value in that unit into SI.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace hexbench::units {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double kMm = 1e-3;                     // m per mm
inline constexpr double kUm = 1e-6;                     // m per µm
inline constexpr double kNm = 1e-9;                     // m per nm
inline constexpr double kDeg = kPi / 180.0;             // rad per degree
inline constexpr double kArcsec = kPi / (180.0 * 3600.0);  // rad per arc second
inline constexpr double kNPerUm = 1e6;                  // (N/m) per (N/µm)
inline constexpr double kMPa = 1e6;                     // Pa per MPa
inline constexpr double kGPa = 1e9;                     // Pa per GPa
inline constexpr double kTonne = 1e3;                   // kg per t

/// One row of the suffix table: a key ending in `suffix` holds a value in `symbol`, and
/// multiplying it by `to_si` gives SI.
struct UnitSuffix {
  std::string_view suffix;
  double to_si;
  std::string_view symbol;
  /// The unit as keys and columns write it, without the underscore: "um", "arcsec", "N_per_um".
  constexpr std::string_view name() const { return suffix.substr(1); }
};

// Longest suffixes first, so that "_N_per_um" is not taken for "_um".
inline constexpr std::array<UnitSuffix, 31> kUnitSuffixes{{
    {"_Nm_per_urad", 1e6, "N·m/µrad"},    // result columns: stiffness and compliance in µrad
    {"_urad_per_Nm", 1e-6, "µrad/(N·m)"},
    {"_N_per_urad", 1e6, "N/µrad"},
    {"_Nm_per_rad", 1.0, "N·m/rad"},
    {"_um_per_N", kUm, "µm/N"},
    {"_Nm_per_um", 1.0 / kUm, "N·m/µm"},
    {"_N_per_um", kNPerUm, "N/µm"},
    {"_um_per_K", kUm, "µm/K"},
    {"_N_per_m", 1.0, "N/m"},
    {"_kg_m2", 1.0, "kg·m²"},
    {"_arcsec", kArcsec, "arcsec"},
    {"_m_per_rad", 1.0, "m/rad"},
    {"_kg_per_m3", 1.0, "kg/m³"},
    {"_mm2", kMm * kMm, "mm²"},
    {"_mm3", kMm * kMm * kMm, "mm³"},
    {"_MPa", kMPa, "MPa"},
    {"_GPa", kGPa, "GPa"},
    {"_deg", kDeg, "deg"},
    {"_mrad", 1e-3, "mrad"},
    {"_urad", 1e-6, "µrad"},
    {"_rad", 1.0, "rad"},
    {"_mm", kMm, "mm"},
    {"_um", kUm, "µm"},
    {"_nm", kNm, "nm"},
    {"_kg", 1.0, "kg"},
    {"_Nm", 1.0, "N·m"},
    {"_N", 1.0, "N"},
    {"_s", 1.0, "s"},
    {"_Hz", 1.0, "Hz"},
    {"_K", 1.0, "K"},
    {"_m", 1.0, "m"},
}};

/// The unit a key or column name carries in its suffix, or nothing for a dimensionless name
/// (`ratio`, `count`).
constexpr std::optional<UnitSuffix> unitOfKey(std::string_view key) {
  for (const UnitSuffix& u : kUnitSuffixes) {
    if (key.size() > u.suffix.size() &&
        key.substr(key.size() - u.suffix.size()) == u.suffix) {
      return u;
    }
  }
  return std::nullopt;
}

/// The unit of a pose axis's small values (errors, offsets, residuals, repeatability): µm for
/// x, y, z (axes 0 to 2) and arcsec for α, β, γ (3 to 5). Every table, plot and message that
/// reports a pose axis takes its unit from here.
constexpr UnitSuffix poseAxisUnit(int axis) {
  return axis < 3 ? UnitSuffix{"_um", kUm, "µm"} : UnitSuffix{"_arcsec", kArcsec, "arcsec"};
}
/// The unit a pose axis is commanded in (scenario keys, command-line options): mm for x, y, z and
/// deg for α, β, γ.
constexpr UnitSuffix poseAxisInputUnit(int axis) {
  return axis < 3 ? UnitSuffix{"_mm", kMm, "mm"} : UnitSuffix{"_deg", kDeg, "deg"};
}

}  // namespace hexbench::units
