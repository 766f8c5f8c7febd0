#pragma once
// Per-pixel min/max decimation of the curves the report draws: a figure shows a series
// through at most two points per pixel column, the ones holding that column's smallest and largest
// value, so a peak or a dip that the full series has is still drawn at that width.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace smcv::analysis {

// Pixel columns of a drawn figure: at least the plot area's width in the report's 900 px SVGs.
inline constexpr int kFigureBins = 800;

// Indices (ascending) of the points kept from (x, y) drawn `bins` columns wide: the first and the
// last point, and in each column the points of smallest and largest finite y. With x ascending (a
// time series) the columns are equal intervals of x over [x_front, x_back]; otherwise (a path in the
// plane) they are equal runs of consecutive points, and the points of smallest and largest x are kept
// as well. A series of at most 2 bins + 2 points is kept whole. x and y have the same size; bins >= 1.
std::vector<std::size_t> min_max_indices(std::span<const double> x, std::span<const double> y, int bins);

// gnuplot's SVG with its curves' paths written compactly: every path made only of absolute moves,
// lines and closes ("M x,y L x,y ... Z", any whitespace between) becomes one absolute move per M and relative lines ("l dx,dy") at 0.1 px,
// computed from the rounded absolute points (no drift), a line that stays on its rounded point
// dropped (a path's first line kept, so a dot stays a dot); indentation at the line starts removed.
// Other paths and all text are left as they are.
std::string compact_svg(const std::string& svg);

}  // namespace smcv::analysis
