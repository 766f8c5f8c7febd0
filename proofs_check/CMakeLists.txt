# Theorem calculators by topic. Ipopt is private to the root and maximum solvers; CGAL (header-only,
# heavy) to stop_zone_exact.cpp, the only translation unit that includes it.
smcv_library(proofs_check_common SOURCES common/terminal_root.cpp DEPS smcv::numerics)
smcv_library(proofs_check_constrained_smc SOURCES constrained_smc/csmc_bounds.cpp constrained_smc/psi_bound.cpp
  constrained_smc/sampling_tolerance.cpp constrained_smc/incremona_bounds.cpp
  constrained_smc/csmc_enclosure.cpp
  DEPS smcv::proofs_check_common smcv::controllers_constrained_smc smcv::plants)
smcv_library(proofs_check_safety SOURCES safety/safety_bounds.cpp safety/stop_zone_exact.cpp
  DEPS smcv::proofs_check_common smcv::controllers_safety PRIVATE_DEPS CGAL::CGAL)
smcv_library(proofs_check_filters SOURCES filters/filter_theorems.cpp
  DEPS smcv::estimators_svsf smcv::estimators_kalman smcv::estimators_combined)
smcv_library(proofs_check_model_free SOURCES model_free/cm_smc_bounds.cpp DEPS smcv::proofs_check_common smcv::plants)
# -frounding-math: no calculator code may assume round-to-nearest at compile time. The enclosures do
# not depend on it: their rounding policy (numerics/interval.hpp) never changes the rounding mode, because
# with Boost's mode-switching policy GCC 12 at -O3 returned [1]/[3] as a point even with this flag
# (GCC bug 34678; tests/test_interval.cpp is the canary).
foreach(target proofs_check_common proofs_check_constrained_smc proofs_check_safety proofs_check_model_free)
  target_compile_options(smcv_${target} PRIVATE -frounding-math)
endforeach()
# A user's plant: the bracket of a supremum over a box (Ipopt local maximum, interval branch-and-bound).
smcv_library(proofs_check_plant SOURCES plant/supremum_bracket.cpp DEPS smcv::numerics PRIVATE_DEPS fmt::fmt)
target_compile_options(smcv_proofs_check_plant PRIVATE -frounding-math)
