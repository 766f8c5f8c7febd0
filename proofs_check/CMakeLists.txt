# Theorem calculators by topic. Ipopt is private to the root and maximum solvers; CGAL (header-only,
# heavy) to stop_zone_exact.cpp, the only translation unit that includes it.
smcv_library(proofs_common SOURCES common/ipopt_problem.cpp common/terminal_root.cpp
  DEPS smcv::core Boost::boost fmt::fmt PRIVATE_DEPS PkgConfig::IPOPT)
smcv_library(proofs_csmc SOURCES constrained_smc/csmc_bounds.cpp constrained_smc/psi_bound.cpp
  DEPS smcv::proofs_common smcv::controllers_csmc smcv::plants)
smcv_library(proofs_safety SOURCES safety/safety_bounds.cpp safety/stop_zone_exact.cpp
  DEPS smcv::proofs_common smcv::controllers_safety PRIVATE_DEPS CGAL::CGAL)
smcv_library(proofs_filters SOURCES filters/filter_theorems.cpp
  DEPS smcv::estimators_svsf smcv::estimators_kalman smcv::estimators_combined)
# Boost.Interval changes the FPU rounding mode; -frounding-math keeps GCC from folding or moving
# floating-point operations across those changes, so the enclosures stay rigorous. (Before the split
# into topic targets this flag reached every calculator only through CGAL's interface options.)
foreach(target proofs_common proofs_csmc proofs_safety)
  target_compile_options(smcv_${target} PRIVATE -frounding-math)
endforeach()
