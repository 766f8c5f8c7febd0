// Per-pixel min/max decimation (analysis/report/decimation.hpp): every pixel column's highest and lowest
// point survive, the kept points are few and in order, and a plain stride subsample (the broken
// variant) loses the spikes that the check is built to notice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/report/decimation.hpp"
#include "analysis/report/report_parts.hpp"

namespace {

using smcv::analysis::min_max_indices;

// The columns' extremes computed from the definition (equal x intervals), independently of the code.
// Returns how many columns lost their largest or smallest value.
int columns_losing_extremes(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::size_t>& kept,
                            int bins) {
  const double x0 = x.front(), w = (x.back() - x.front()) / bins;
  std::vector<double> hi(bins, -INFINITY), lo(bins, INFINITY), khi(bins, -INFINITY), klo(bins, INFINITY);
  auto column = [&](double xi) { return std::min(bins - 1, static_cast<int>((xi - x0) / w)); };
  for (std::size_t i = 0; i < x.size(); ++i) hi[column(x[i])] = std::max(hi[column(x[i])], y[i]), lo[column(x[i])] = std::min(lo[column(x[i])], y[i]);
  for (std::size_t i : kept) khi[column(x[i])] = std::max(khi[column(x[i])], y[i]), klo[column(x[i])] = std::min(klo[column(x[i])], y[i]);
  int lost = 0;
  for (int b = 0; b < bins; ++b) lost += hi[b] != khi[b] || lo[b] != klo[b];
  return lost;
}

// A noisy sine of n samples with `spikes` one-sample spikes up and down (seeded).
void spiky_series(std::size_t n, int spikes, unsigned seed, std::vector<double>& x, std::vector<double>& y) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.01);
  std::uniform_int_distribution<std::size_t> where(1, n - 2);
  x.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = 0.001 * static_cast<double>(i), y[i] = std::sin(x[i]) + noise(rng);
  for (int s = 0; s < spikes; ++s) y[where(rng)] += (s % 2 ? -1 : 1) * 50.0;
}

TEST(Decimation, EveryColumnKeepsItsExtremesAndTheStrideSubsampleLosesSpikes) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::printf("seed %u\n", seed);
    std::vector<double> x, y;
    spiky_series(350000, 40, seed, x, y);
    const int bins = smcv::analysis::kFigureBins;
    const auto kept = min_max_indices(x, y, bins);
    EXPECT_LE(kept.size(), 2u * bins + 2);
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), x.size() - 1);
    EXPECT_EQ(columns_losing_extremes(x, y, kept, bins), 0);
    EXPECT_EQ(*std::max_element(y.begin(), y.end()), y[*std::max_element(kept.begin(), kept.end(), [&](auto a, auto b) { return y[a] < y[b]; })]);
    // The broken variant: the same number of points taken at a fixed stride.
    std::vector<std::size_t> stride;
    for (std::size_t i = 0; i < x.size(); i += x.size() / kept.size()) stride.push_back(i);
    EXPECT_GT(columns_losing_extremes(x, y, stride, bins), 20) << "the check must notice lost spikes";
  }
}

TEST(Decimation, APathKeepsTheExtremesOfBothCoordinates) {
  // A circle traversed 30 times with one excursion in x: not a time series.
  std::vector<double> x, y;
  for (int i = 0; i < 200000; ++i) {
    const double a = 2 * M_PI * i / 200000.0 * 30;
    x.push_back(std::cos(a) + (i == 123457 ? 3.0 : 0.0));
    y.push_back(std::sin(a));
  }
  const auto kept = min_max_indices(x, y, 100);
  EXPECT_LE(kept.size(), 4u * 100 + 2);
  EXPECT_TRUE(std::find(kept.begin(), kept.end(), 123457u) != kept.end());
}

TEST(Decimation, ShortSeriesAreKeptWholeAndBadArgumentsRefused) {
  const std::vector<double> x{0, 1, 2}, y{5, -1, 3};
  EXPECT_EQ(min_max_indices(x, y, 1), (std::vector<std::size_t>{0, 1, 2}));   // at most 2 bins + 2 points
  EXPECT_THROW(min_max_indices(x, std::vector<double>{1, 2}, 10), std::invalid_argument);
  EXPECT_THROW(min_max_indices(x, y, 0), std::invalid_argument);
}

TEST(Decimation, SeriesDataWritesTheDecimatedBlocksWithTheSpike) {
  std::vector<double> x, y;
  spiky_series(100000, 2, 7, x, y);
  const auto dir = std::filesystem::temp_directory_path() / "smcv_test_decimation";
  std::filesystem::create_directories(dir);
  const std::string cmd = smcv::analysis::series_data(dir, "s.dat", {{"spiky", "l", x, y}, {"", "p", {0, 1}, {2, 3}}});
  EXPECT_EQ(cmd, "'s.dat' index 0 u 1:2 w l t 'spiky', 's.dat' index 1 u 1:2 w p notitle");
  std::ifstream f(dir / "s.dat");
  int lines = 0;
  double top = -INFINITY;
  for (std::string line; std::getline(f, line) && !line.empty(); ++lines) top = std::max(top, std::stod(line.substr(line.find(' '))));
  EXPECT_LE(lines, 2 * smcv::analysis::kFigureBins + 2);
  EXPECT_NEAR(top, *std::max_element(y.begin(), y.end()), 1e-8);
}

}  // namespace

namespace {

// The absolute points an SVG path of M, L, l commands draws (the grammar compact_svg writes).
std::vector<std::pair<double, double>> path_points(const std::string& d) {
  std::vector<std::pair<double, double>> pts;
  const char* p = d.c_str();
  char cmd = 0;
  double x = 0, y = 0;
  while (*p) {
    if (*p == ' ' || *p == ',') { ++p; continue; }
    if (std::isalpha(static_cast<unsigned char>(*p))) { cmd = *p++; continue; }
    char* end = nullptr;
    const double a = std::strtod(p, &end);
    p = end;
    while (*p == ',' || *p == ' ') ++p;
    const double b = std::strtod(p, &end);
    p = end;
    if (cmd == 'l') x += a, y += b;
    else x = a, y = b;
    pts.push_back({x, y});
  }
  return pts;
}

// Largest coordinate difference between two point sequences of the same length (infinity otherwise).
double worst_difference(const std::vector<std::pair<double, double>>& a, const std::vector<std::pair<double, double>>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, std::abs(a[i].first - b[i].first), std::abs(a[i].second - b[i].second)});
  return worst;
}

TEST(CompactSvg, CurvesKeepTheirPointsToATwentiethOfAPixelAndTheDeltaRoundingVariantDrifts) {
  std::mt19937_64 rng(11);
  std::printf("seed 11\n");
  std::uniform_real_distribution<double> step(0.0, 0.37);
  std::vector<std::pair<double, double>> pts{{66.48, 165.64}};
  std::string d = "M66.48,165.64";
  for (int i = 0; i < 20000; ++i) {
    pts.push_back({pts.back().first + step(rng) * 0.05, pts.back().second + step(rng) - 0.18});
    d += fmt::format(" L{:.2f},{:.2f}", pts.back().first, pts.back().second);
  }
  for (auto& p : pts) p = {std::round(p.first * 100) / 100, std::round(p.second * 100) / 100};   // what gnuplot printed
  const std::string svg = "<svg>\n\t<path stroke='red' d='" + d + "'/>\n\t<path id='gpPt0' d='M-1,0 h2 M0,-1 v2'/>\n</svg>\n";
  const std::string compact = smcv::analysis::compact_svg(svg);
  EXPECT_LT(compact.size(), svg.size() * 6 / 10);
  EXPECT_NE(compact.find("<path id='gpPt0' d='M-1,0 h2 M0,-1 v2'/>"), std::string::npos) << "other paths untouched";
  EXPECT_EQ(compact.find("\n\t"), std::string::npos) << "indentation removed";
  const auto start = compact.find("d='") + 3;
  const auto drawn = path_points(compact.substr(start, compact.find('\'', start) - start));
  // Drawn: every point to the nearest tenth of a pixel, a point on the previous one's tenth dropped.
  std::vector<std::pair<double, double>> expected;
  for (const auto& [x, y] : pts) {
    const std::pair<double, double> r{std::round(x * 10) / 10, std::round(y * 10) / 10};
    if (expected.size() < 2 || std::abs(r.first - expected.back().first) + std::abs(r.second - expected.back().second) > 1e-9)
      expected.push_back(r);
  }
  EXPECT_LE(worst_difference(drawn, expected), 1e-6);
  EXPECT_GT(drawn.size(), pts.size() / 2);
  // The broken variant: relative steps rounded one by one (not from the rounded absolute points) drift.
  std::string naive = "M66.5,165.6";
  for (std::size_t i = 1; i < pts.size(); ++i)
    naive += fmt::format(" l{:.1f},{:.1f}", pts[i].first - pts[i - 1].first, pts[i].second - pts[i - 1].second);
  EXPECT_GT(worst_difference(path_points(naive), pts), 0.5) << "the check must notice accumulated rounding";
}

TEST(CompactSvg, ADotStaysADotAndMultiLinePathsWithClosesAreRead) {
  EXPECT_EQ(smcv::analysis::compact_svg("<path d='M10.00,20.00 L10.01,20.01 '/>"), "<path d='M10,20l0,0'/>");
  EXPECT_EQ(smcv::analysis::compact_svg("<path d='M66.48,49.51 L66.48,350.70\n\t\tL876.92,350.70 Z  M1.00,2.00 L1.50,2.00'/>"),
            "<path d='M66.5,49.5l0,301.2 810.4,0ZM1,2l.5,0'/>");
}

}  // namespace
