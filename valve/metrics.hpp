// Clinical measures of a valve run as plain functions of plain arrays (the monitor and, later, Lua
// use them): geometric orifice area from the free edge (the events of GOA(t): events.hpp),
// principal and von Mises stresses, and the texts of valve_metrics.json, goa.csv, goa.svg and
// goa_systole.svg.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "valve/events.hpp"

namespace valsalva::valve {

using Point2 = std::array<double, 2>;
using Point3 = std::array<double, 3>;

/// The modelled sector of the valve, seen along its axis.
struct Sector {
  Point3 point{0, 0, 0};     ///< a point of the valve axis (mm)
  Point3 axis{0, 0, 1};      ///< axis direction (any length)
  Point3 bisector{1, 0, 0};  ///< middle of the sector (its part normal to the axis is used)
  double half_angle_deg = 60;
  double copies = 3;         ///< valve area = copies x the sector's area
};

/// Signed shoelace area of a closed polygon (last point joins the first); > 0 counter-clockwise.
double polygon_area(std::span<const Point2> polygon);

/// The part of a polygon inside the wedge |atan2(y, x)| <= half_angle (apex at the origin, radians
/// < pi/2), by clipping against its two half-planes (Sutherland-Hodgman).
std::vector<Point2> clip_to_wedge(std::span<const Point2> polygon, double half_angle);

/// Points in sector coordinates: origin on the axis, x along the bisector, y = axis x bisector
/// (the axial component is dropped).
std::vector<Point2> to_sector(std::span<const Point3> points, const Sector& sector);

/// Geometric orifice area (mm^2): copies x |area of the polygon axis point -> free-edge points
/// (commissure to commissure) -> axis point|, the polygon first clipped to the sector. A free
/// edge lying on the two cut planes encloses nothing.
double goa_mm2(std::span<const Point3> free_edge, const Sector& sector);

/// Principal stresses, largest first, of a symmetric tensor given as (xx, yy, zz, xy, yz, zx).
std::array<double, 3> principal_stresses(const double s[6]);
/// Von Mises (effective) stress of (xx, yy, zz, xy, yz, zx).
double von_mises(const double s[6]);

/// A largest stress: its value (MPa), element id and time (s).
struct StressPeak {
  double value = kNoValue;
  long long element = 0;
  double time = kNoValue;
};
/// Stresses of one element at an instant (MPa, s).
struct PointStress {
  double time = kNoValue, von_mises = kNoValue, max_principal = kNoValue;
};
struct CriticalPoint {
  std::string name;  ///< "belly", "attachment"
  long long element = 0;
  PointStress at_max_opening, at_closure;
};

/// Everything valve_metrics.json holds.
struct ValveMetrics {
  OpeningTimes times;  ///< areas in cm^2, times in s
  double f_lo = 0.05, f_hi = 0.90, min_open = 0.05;  ///< thresholds (min_open in cm^2)
  StressPeak max_principal, von_mises;                      ///< over the leaflet and the run
  StressPeak max_principal_at_opening, von_mises_at_opening;  ///< over the leaflet at maximum opening
  StressPeak max_principal_at_closure, von_mises_at_closure;  ///< ... at full closure (or the regurgitant instant)
  std::vector<CriticalPoint> critical;
  long long samples = 0;
  double end_time = kNoValue;
  int run_status = 0;
  std::string run_message;
  bool complete = false;  ///< false while the run is going (files written along the way)
};

/// valve_metrics.json (NaN as null).
std::string metrics_json(const ValveMetrics& m);
/// goa.csv: header "time_s,goa_cm2", one row per sample.
std::string goa_csv(std::span<const double> t, std::span<const double> goa_cm2);

/// A pressure trace for the plot (MPa against s; drawn in mmHg).
struct Trace {
  std::string label;
  std::vector<double> t, value;
};
/// goa.svg: GOA(t) (left axis, cm^2) over the pressures (right axis, mmHg); self-contained SVG.
std::string goa_svg(std::span<const double> t, std::span<const double> goa_cm2, const std::vector<Trace>& pressures,
                    const std::string& title, const OpeningTimes& times);

/// goa_systole.svg: GOA as a percentage of its maximum against time as a percentage of systole
/// (0 % opening starts, 100 % full closure), as thesis Fig. 4.6 plots the in-vitro camera's
/// curve; a note in place of the curve while ET is not known.
std::string goa_systole_svg(std::span<const double> t, std::span<const double> goa_cm2, const std::string& title,
                            const OpeningTimes& times);

}  // namespace valsalva::valve
